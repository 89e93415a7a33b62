# Straight roll of 360 deg (Borri, Bottasso & Montelaghi 1997, eq. 11;
# docs/method.md section 5.1), the file form of the C++ maneuver
# maneuvers/straight_roll.cc: level straight flight at V i_1 while the roll
# angle follows
#   phi(t) = 22.5 deg (cos(3 pi t / T) - 9 cos(pi t / T) + 8),
# from 0 to 360 deg with zero rate at both ends. Format: docs/maneuvers.md.
name: straight_roll
description: 360 deg roll along a straight level path (file form)
period_s: 6
elements: 61
speed_m_s: aircraft          # the aircraft file's airspeed (A-4D: 193.2432)
motion:
  position:
    - line: {direction: [1, 0, 0]}   # x = V t i_1
  roll_deg:                  # cos(a) written as sin(a + 90 deg)
    - polynomial: {coefficients: [180]}
    - sinusoid: {amplitude: 22.5, cycles: 1.5, phase_deg: 90}
    - sinusoid: {amplitude: -202.5, cycles: 0.5, phase_deg: 90}
  angular_velocity: derived  # v x a / |v|^2 + phi_dot v / |v| = phi_dot i_1
constraints:
  - type: element_velocity   # v_i = V i_1 (3 per element)
  - type: roll_angle         # phi(alpha_j) = phi(t_j) (1 per node)
