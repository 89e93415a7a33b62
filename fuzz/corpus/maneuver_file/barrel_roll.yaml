# A barrel roll to the right: the centre of mass flies a helix of 60 m
# radius about the i_1 axis in 12 s, advancing V T, starting at the bottom,
# coordinated (zero sideslip), so that the lift carries the required
# specific force a - g i_3 and rolls once around with it. The centripetal
# acceleration 60 (2 pi / 12)^2 = 16.4 m/s^2 exceeds g, so the lift turns
# through 360 deg: 2.7 g at the bottom, 0.7 g inverted at the top, a mean
# roll rate of 30 deg/s, throttle 0.03-0.91: a barrel roll a pilot flies,
# unlike the paper's helicoidal roll (a 15 m helix with the wings normal to
# a prescribed direction, which forces knife-edge sideslip at the sides and
# 1.7 T_max). In 14 s (0.2 g at the top) the continuous flight of the
# controls drifted (the deviation did not fall with n beyond 241).
name: barrel_roll
description: 360 deg barrel roll, coordinated, helix of 60 m radius in 12 s
period_s: 12
elements: 61
speed_m_s: aircraft
offset_m: [2318.9184, 0, 0]
motion:
  position:                    # phase 90 deg: (0, 0, R) at t = 0, below
    - helix: {radius_m: 60, pitch_m: 2318.9184, phase_deg: 90}
    - polynomial: {axis: z, coefficients: [-60]}   # x(0) = 0, axis 60 m up
  angular_velocity:            # one roll per period about i_1
    - expression: {axis: x, value: "2*pi/T"}
constraints:
  - type: path
  - type: symmetric_flight
