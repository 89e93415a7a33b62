# Helicoidal roll of 360 deg (Borri, Bottasso & Montelaghi 1997;
# docs/method.md section 5.2), the file form of the C++ maneuver
# maneuvers/helicoidal_roll.cc: the centre of mass flies the helix of radius
# R = 50 ft and pitch p = 7608 ft about i_1,
#   x(t) = ((p/T) t, R cos chi, R sin chi),   chi = 2 pi t / T,
# and the wing stays normal to e_0 = R(chi i_1) i_3: one roll per turn.
# Format: docs/maneuvers.md.
name: helicoidal_roll
description: 360 deg roll along a helix, R 50 ft, pitch 7608 ft (file form)
period_s: 12
elements: 101
speed_m_s: aircraft
offset_m: [2318.9184, 0, 0]   # x(T) = x(0) + one pitch along i_1
motion:
  position:
    - helix: {radius_m: 15.24, pitch_m: 2318.9184, turns: 1}
  roll_deg:                   # chi(t), the angle of e_0 about i_1
    - ramp: {change: 360}
  angular_velocity:           # as the C++ maneuver: (2 pi / T) i_1
    - expression: {axis: x, value: "2*pi/T"}
constraints:
  - type: path                # x_j = x(t_j), nodes 2..n+1 (3 per node)
  - type: wing_axis           # e_2 . e_0(t_j) = 0 (1 per node)
