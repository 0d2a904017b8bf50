"""Constant-speed wedge entry (deadrise 30 deg, V = 1 m/s, no gravity): the force coefficient
C = F / (rho V^3 t) against Zhao & Faltinsen's 14.1, per scheme.

    python scripts/wedge_constant_speed.py [--set PATH=VALUE ...] [--dx 0.005] [--tank-scale 3]
        [--c0 auto] [--t-end 0.07]

The run is sph_floating/studies/constant_speed_wedge.py, the one the slow test uses: by default
the tank 3 m long with 1.8 m of water (--tank-scale 1: the CI test's 1 m x 0.6 m, whose walls
confine the flow), the default scheme's automatic c0, to 0.07 s (the chine at 0.073 s). Prints C
by a least-squares fit of F = C rho V^3 t where the Wagner half-width spans 10 dx to the end, the
force's noise (RMS of F minus its 2 ms moving average, over the window, / mean F), and C fitted to
the impulse over the same window, I(t) = C rho V^3 t^2 / 2, which integrates the closed tank's
acoustic ringing away.
"""

from __future__ import annotations

import argparse

from sph_floating.studies.constant_speed_wedge import constant_speed_entry


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dx", type=float, default=0.005)
    ap.add_argument("--set", action="append", default=[], metavar="PATH=VALUE")
    ap.add_argument("--t-end", type=float, default=0.07, help="end of the entry [s] (chine at 0.073 s)")
    ap.add_argument("--c0", default="auto", help="sound speed [m/s] or auto (the default)")
    ap.add_argument("--tank-scale", type=float, default=3.0, help="tank size over 1 m x 0.6 m of water")
    args = ap.parse_args()
    c0 = args.c0 if args.c0 == "auto" else float(args.c0)
    r = constant_speed_entry(args.dx, args.set, args.t_end, c0, args.tank_scale)
    label = (f"{' '.join(args.set) or 'default'}, tank x{args.tank_scale:g}, c0 {r['c0']:.3g}, "
             f"to {args.t_end:g} s")  # as run: --set may change it
    print("| run | C (force fit) | against 14.1 | noise | C (impulse fit) | against 14.1 | wall [s] |")
    print("|---|---|---|---|---|---|---|")
    print(f"| {label} | {r['C']:.2f} | {r['error']:+.1%} | {r['noise']:.1%} | {r['C_impulse']:.2f} | "
          f"{r['error_impulse']:+.1%} | {r['wall_s']:.0f} |")


if __name__ == "__main__":
    main()
