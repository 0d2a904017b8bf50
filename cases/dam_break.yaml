# yaml-language-server: $schema=../schema/case.schema.json
name: dam_break
description: >
  Collapse of a water column of width a and height 2a (n^2 = 2) in a tank, as in Martin & Moyce
  (1952). a = 0.1 m here (the experiment used a = 2.25 in); the surge front x/a against
  T = t sqrt(2 g / a) does not depend on a. The tank is long enough that the front does not reach
  the far wall before T = 3.5.
tank: {length: 0.6, height: 0.3}
fluid:
  density: 1000.0
  sound_speed: auto
  blocks:
    - {x: [0.0, 0.1], z: [0.0, 0.2]}
numerics: {dx: 0.004}
time: {t_end: 0.3, output_every: 0.01}
output: {vtu: true}
reference: {metric: martin_moyce_front, params: {column_width: 0.1}}
