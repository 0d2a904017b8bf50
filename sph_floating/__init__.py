"""sph_floating: 2D WCSPH of free-surface water with floating rigid bodies."""

__version__ = "0.1.0"
