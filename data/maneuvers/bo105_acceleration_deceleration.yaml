# The ADS-33E acceleration and deceleration mission task element for the
# Bo105: from hover, accelerate along i_1 to 50 kn (V_max = 25.72 m/s), then
# decelerate back to a hover, at constant heading and height, over 353 m in
# 30 s. The speed is V_max 64 (s (1 - s))^3, s = t / T, whose acceleration
# and jerk vanish at both ends (so that each end is a hover trim and the
# attitude rate starts and ends at zero), so
#   x(t) = 64 V_max T (s^4 / 4 - 3 s^5 / 5 + s^6 / 2 - s^7 / 7),
# x(T) = 64 V_max T / 140 = 352.8 m; peak acceleration 3.08 V_max / T =
# 2.6 m/s^2 (about 15 deg of pitch either way). It starts and ends in the
# same hover trim at different places, posed here as a two-point problem
# (docs/method.md section 11; the periodic form with offset_m:
# [352.8, 0, 0] poses it too).
name: bo105_acceleration_deceleration
description: ADS-33E acceleration-deceleration, hover to 50 kn to hover over 353 m (Bo105)
aircraft: bo105
period_s: 30
elements: 61
speed_m_s: 25.72            # V_max (the variable V of the expression)
boundary: split
start: {hover: true, heading_deg: 0}
end: {hover: true, heading_deg: 0}
motion:
  position:
    - expression:
        axis: x
        value: "64*V*T*((t/T)^4/4 - 3*(t/T)^5/5 + (t/T)^6/2 - (t/T)^7/7)"
  heading_deg:
    - polynomial: {coefficients: [0]}
constraints:
  - type: path               # 3 per node
  - type: heading            # 1 per node
