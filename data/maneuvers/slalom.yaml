# A slalom: a sinusoidal lateral path of 100 m amplitude and 24 s period,
# coordinated. The peak lateral acceleration 100 (2 pi / 24)^2 =
# 6.9 m/s^2 needs about 35 deg of bank, reversed every 12 s at about
# 10 deg/s of roll rate: an easy S-turn for the A-4D at 634 ft/s.
name: slalom
description: sinusoidal lateral path, 100 m amplitude, 24 s, coordinated
period_s: 24
elements: 61
speed_m_s: aircraft
motion:
  position:
    - line: {direction: [1, 0, 0]}
    - sinusoid: {axis: y, amplitude: 100, cycles: 1}
constraints:
  - type: path
  - type: symmetric_flight
