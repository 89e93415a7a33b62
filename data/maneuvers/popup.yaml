# A pop-up: a wings-level climb of 150 m by a quintic transition over 16 s
# of a 20 s period, from level flight to level flight 150 m higher. Peak
# climb rate 1.875 * 150 / 16 = 17.6 m/s (a 5.2 deg climb angle), peak
# vertical acceleration 5.77 * 150 / 16^2 = 3.4 m/s^2 (+-0.35 g): the
# gentle pop-up of a low-level attack profile, well inside the A-4D's
# thrust at 634 ft/s.
name: popup
description: 150 m quintic climb over 16 s, wings level, level to level
period_s: 20
elements: 61
speed_m_s: aircraft
motion:
  position:
    - line: {direction: [1, 0, 0]}
    - quintic: {axis: z, amplitude: -150, start_s: 2, end_s: 18}
  roll_deg:
    - polynomial: {coefficients: [0]}
constraints:
  - type: path
  - type: roll_angle
