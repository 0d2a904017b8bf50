# yaml-language-server: $schema=../schema/case.schema.json
name: box_in_waves
description: >
  The seed's box in waves (Doring et al.): a square box of density 500 kg/m^3 is launched just
  above calm water; a square of half the water's density floats stably with a diagonal vertical,
  45 deg from its launch attitude. After three wave periods of calm, a piston wavemaker starts,
  X(t) = A sin(omega (t - t_delay)) with the seed's A = 0.03572 m and omega = 6.5222 rad/s
  (T = 0.963 s), and a sloping beach damps the waves. The seed gives neither the tank nor the
  box size; chosen here: water depth 0.5 m (kh = 2.22, wavelength 1.42 m, linear wave height
  0.126 m, 64 % of the breaking steepness), a 0.3 m box 3.3 m (2.3 wavelengths) from the paddle,
  a 1:3.3 beach from x = 5 m. The box rolls about 45 deg with a period of 1.1 s, lightly
  damped; so far from the paddle, the waves (a one-period ramp softens their front) reach it at
  about t = 6 s. The launch angle of 2 deg stands for the imperfection of a real
  launch: the upright attitude is an unstable equilibrium. The default scheme (wendland_hydrostatic,
  with delta-SPH) matters here: without density diffusion a body that lands on the water keeps a
  spuriously compressed layer of fluid under it. On it the box rolls within 39.1-49.5 deg over
  5-6 s, and the upstream gauge (1.5 m) sees 0.087 m over 6.0-8.5 s, 31 % below the linear
  height (scripts/box_in_waves_report.py): the same at dx = 0.01; without the box 21 % below
  (its own radiated waves reach the gauge), and the steep wave's linear height is not reached
  (docs/schemes.md, "One scheme for every scene").
  The automatic c0 (31 m/s) is kept: with c0 = 20 m/s the landing and the rolling corners reached
  Mach 0.14.
tank: {length: 7.0, height: 1.0}
fluid:
  density: 1000.0
  sound_speed: auto
  blocks:
    - {x: [0.1, 7.0], z: [0.0, 0.5]}
wavemaker: {kind: piston, x: 0.1, amplitude: 0.03572, omega: 6.5222, t_delay: 2.89, ramp_periods: 1.0}
beach: {x_start: 5.0, slope: 0.3}
bodies:
  box:
    shape: {kind: box, width: 0.3, height: 0.3}
    density: 500.0
    position: [3.4, 0.66]
    angle_deg: 2.0
gauges:
  every: 0.02
  probes:
    upstream: {x: 1.5}
    before_box: {x: 2.9}
numerics: {dx: 0.02}
time: {t_end: 11.0, output_every: 0.05}
output: {vtu: true}
