# yaml-language-server: $schema=../schema/case.schema.json
name: still_water
description: >
  A tank of water at rest. The pressure must stay hydrostatic, rho0 g (H - z), the water still,
  and the density within 1 % of rho0.
tank: {length: 0.5, height: 0.4}
fluid:
  density: 1000.0
  sound_speed: auto
  blocks:
    - {x: [0.0, 0.5], z: [0.0, 0.3]}
numerics: {dx: 0.01}
time: {t_end: 1.0, output_every: 0.1}
output: {vtu: true}
reference: {metric: hydrostatic_pressure, params: {depth: 0.3}}
