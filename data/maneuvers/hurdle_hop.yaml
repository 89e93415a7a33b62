# A hurdle-hop: a 40 m cosine bump in altitude over 10 s at constant ground
# speed, wings level. The vertical acceleration is 20 (2 pi / 10)^2 =
# 7.9 m/s^2 at most, so the load factor swings between 1.8 g (pulling up at
# the start and the end) and 0.2 g (pushing over the top): a firm but
# ordinary terrain-masking hop for the A-4D at 634 ft/s.
name: hurdle_hop
description: 40 m cosine bump in altitude over 10 s, wings level
period_s: 10
elements: 61
speed_m_s: aircraft
motion:
  position:
    - line: {direction: [1, 0, 0]}
    - cosine_bump: {axis: z, amplitude: -40, start_s: 0, end_s: 10}   # up
  roll_deg:
    - polynomial: {coefficients: [0]}
constraints:
  - type: path
  - type: roll_angle
