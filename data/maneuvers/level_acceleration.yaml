# A level acceleration of the A-4D from 150 to 200 m/s in 30 s, straight
# and wings level at 15,000 ft: a maneuver between two different trims
# (docs/method.md section 11). The speed follows the quintic smooth step
#   V(t) = 150 + 50 (10 s^3 - 15 s^4 + 6 s^5),   s = t / T,
# so x(t) = 150 t + 50 T (2.5 s^4 - 3 s^5 + s^6) (the coefficients below are
# 50 T 2.5 / T^4 = 1/216, -50 T 3 / T^5 = -1/5400, 50 T / T^6 = 1/486000):
# zero acceleration and jerk at both ends (steady trims, and no start for
# the elements' alternating mode, docs/method.md section 11.3), a peak of
# 1.875 * 50 / 30 = 3.1 m/s^2 (0.32 g) at mid-maneuver, which needs 0.96 of
# the maximum thrust. Over 20 s the same step needs 1.34 of it.
name: level_acceleration
description: level straight acceleration from 150 to 200 m/s in 30 s (A-4D)
period_s: 30
elements: 61
speed_m_s: 150
boundary: split
start: {speed_m_s: 150, flight_path_deg: 0, heading_deg: 0, bank_deg: 0}
end: {speed_m_s: 200, flight_path_deg: 0, heading_deg: 0, bank_deg: 0}
motion:
  position:
    - line: {velocity_m_s: [150, 0, 0]}   # the steady part (trim A's speed)
    - polynomial:                         # the departure from it
        axis: x
        coefficients: [0, 0, 0, 0, 4.629629629629630e-3,
                       -1.851851851851852e-4, 2.057613168724280e-6]
  roll_deg:
    - polynomial: {coefficients: [0]}
constraints:
  - type: path               # 3 per node
  - type: roll_angle         # 1 per node
