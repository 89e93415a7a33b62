# The Bo105 from hover to 60 kn (30.87 m/s) level flight along i_1 in 30 s
# at constant heading: a transition between two different trims
# (docs/method.md section 11). The speed follows the quintic smooth step
#   V(t) = V_B (10 s^3 - 15 s^4 + 6 s^5),   s = t / T,   V_B = 30.8667 m/s,
# so x(t) = V_B T (2.5 s^4 - 3 s^5 + s^6): hover at t = 0, steady level
# flight at t = T, both with zero acceleration and jerk, a peak
# acceleration of 1.875 V_B / T = 1.93 m/s^2 (about 11 deg of nose-down
# pitch) at mid-transition, over 463 m.
name: bo105_transition
description: hover to 60 kn level flight in 30 s, constant heading (Bo105)
aircraft: bo105
period_s: 30
elements: 61
speed_m_s: 30.8667          # V_B (no term uses V here)
boundary: split
start: {hover: true, heading_deg: 0}
end: {speed_m_s: 30.8667, flight_path_deg: 0, heading_deg: 0}
motion:
  position:
    - expression:
        axis: x
        value: "30.8667*T*(2.5*(t/T)^4 - 3*(t/T)^5 + (t/T)^6)"
  heading_deg:               # constant heading
    - polynomial: {coefficients: [0]}
constraints:
  - type: path               # 3 per node
  - type: heading            # 1 per node
