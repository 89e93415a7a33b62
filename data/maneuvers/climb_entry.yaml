# A climb entry of the A-4D: from straight level flight into a steady
# 10 deg climb at its reference speed V = 193.2432 m/s (634 ft/s), wings
# level, a maneuver between two different trims (docs/method.md section
# 11). The path's velocity turns from V i_1 to V (cos 10 deg i_1 -
# sin 10 deg i_3) (i_3 is down) by the quintic smooth step
#   w(s) = 10 s^3 - 15 s^4 + 6 s^5,   s = t / T,   T = 10 s:
#   x_dot = V (1 - (1 - cos 10 deg) w),   z_dot = -V sin 10 deg w,
# whose integral W(s) = T (2.5 s^4 - 3 s^5 + s^6) gives the path. The speed
# is V at both ends and dips by 0.4 % at mid-entry (the chord of the turn
# of the velocity); the pull-up peaks at 1.875 * V sin 10 deg / T =
# 6.3 m/s^2 of climb acceleration (a load factor of 1.2).
name: climb_entry
description: level flight into a steady 10 deg climb at constant speed (A-4D)
period_s: 10
elements: 61
speed_m_s: aircraft
boundary: split
start: {speed_m_s: 193.2432, flight_path_deg: 0, heading_deg: 0, bank_deg: 0}
end: {speed_m_s: 193.2432, flight_path_deg: 10, heading_deg: 0, bank_deg: 0}
motion:
  position:
    - line: {direction: [1, 0, 0]}   # V t i_1, trim A
    - expression:
        axis: x
        value: "-V*(1-cos(10*pi/180))*T*(2.5*(t/T)^4 - 3*(t/T)^5 + (t/T)^6)"
    - expression:
        axis: z
        value: "-V*sin(10*pi/180)*T*(2.5*(t/T)^4 - 3*(t/T)^5 + (t/T)^6)"
  roll_deg:
    - polynomial: {coefficients: [0]}
constraints:
  - type: path               # 3 per node
  - type: roll_angle         # 1 per node
