# yaml-language-server: $schema=../schema/case.schema.json
name: wedge
description: >
  Free-fall water entry of a wedge, after the drop test of Xu, Troesch & Peterson (1998) used by
  Doring et al.: released 0.61 m above calm water with a 5 deg clockwise heel. The experiment's
  wedge geometry is not given in the seed; this wedge is a documented, plausible stand-in:
  deadrise 30 deg, breadth 0.6 m, 100 kg per metre of span (a free-fall Wagner model of it peaks
  about 14 ms after entry, close to the seed's 0.365 s peak). The fall through air is ballistic,
  so the run starts with the keel 0.02 m above the water, at the speed and time of the free fall
  from 0.61 m: V = sqrt(2 g 0.59) = 3.402 m/s at t = sqrt(2 0.59 / g) = 0.3468 s; entry is at
  t = 0.3527 s on the experiment's clock. The centre of gravity lies 2/3 of the wedge height
  above the keel; with the heel it sits at (keel_x + 0.01006, keel_z + 0.11503). The automatic sound speed
  is 10 x the speed of the fastest water the entry throws up, Wagner's jet: 2 dc/dt along the
  body plus the entry speed V = 3.459 m/s, with dc/dt = pi V / (2 tan 25 deg) = 11.65 m/s the
  speed at which the wetted surface spreads on the flatter (25 deg) side: 267.6 m/s. On the
  default scheme (wendland_hydrostatic: Wendland C2, h = 1.5 dx, delta-SPH, half-space body
  pressure, a body the water never pulls, walls that damp the water's normal approach) at
  dx = 5 mm (51 000 particles, 5 480 steps, 162 s on a 2-core AMD EPYC on a day when the
  scheme before took the same, 96-109 s the day before): no warning; load noise 12 %, 4 ms peak 1.03 x the added-mass model's at 0.3679 s (the
  model's: 0.3708 s), speed lost 20 / 40 ms after entry 0.66 / 1.42 m/s (model 0.60 / 1.38)
  (docs/schemes.md, "Wall dissipation").
tank: {length: 2.0, height: 1.0}
fluid:
  density: 1000.0
  sound_speed: auto
  blocks:
    - {x: [0.0, 2.0], z: [0.0, 0.6]}
bodies:
  wedge:
    shape: {kind: wedge, deadrise_deg: 30.0, breadth: 0.6}
    mass: 100.0
    position: [1.01006, 0.73503]
    angle_deg: -5.0
    velocity: [0.0, -3.402]
numerics: {dx: 0.005}
time: {start: 0.3468, t_end: 0.42, output_every: 0.005}
output: {vtu: true}
reference: {metric: richardson, quantity: bodies.wedge.max_acceleration_z}
