# yaml-language-server: $schema=../schema/case.schema.json
name: regular_waves
description: >
  Mild-steepness regular waves from a piston wavemaker in a flat tank, damped by a 1:4 beach.
  Water depth h = 0.3 m, period T = 1.0 s (kh = 1.39, wavelength 1.36 m), target height
  H = 0.04 m (H/L = 0.03, a fifth of Miche's breaking limit); the stroke comes from Biesel's
  transfer function. Gauges g1 to g3 lie between 2h and one wavelength from the paddle, where the
  evanescent modes have died out; g4 and g5, half a wavelength apart... see README for the
  reflection analysis. Incident waves reach g3 at about t = 2.5 s; the reflection from the beach
  is back at g3 after t = 6 s.
tank: {length: 4.5, height: 0.5}
fluid:
  density: 1000.0
  sound_speed: auto
  blocks:
    - {x: [0.1, 4.5], z: [0.0, 0.3]}
wavemaker: {kind: piston, x: 0.1, wave_height: 0.04, period: 1.0, ramp_periods: 1.0}
beach: {x_start: 3.0, slope: 0.25}
gauges:
  every: 0.01
  probes:
    g1: {x: 0.7}
    g2: {x: 0.95}
    g3: {x: 1.2}
    g4: {x: 1.45}
    p1: {kind: pressure, x: 0.95, z: 0.1}
numerics: {dx: 0.01, h_over_dx: 1.3, viscosity_alpha: 0.02}
time: {t_end: 6.0, output_every: 0.1}
output: {vtu: false}
reference: {metric: biesel_wave_height}
