# A slalom after the ADS-33E slalom mission task element: the Bo105 at 60 kn
# (30.867 m/s) weaves through gates 152.5 m (500 ft) apart on alternate
# sides, the path y = A sin(2 pi x / lambda) with lambda = 305 m and A = 15 m
# (50 ft), one cycle in T = lambda / V = 9.8812 s. The peak lateral
# acceleration A (2 pi / T)^2 = 6.06 m/s^2 needs about 32 deg of bank,
# reversed every 4.9 s: an aggressive but standard low-level task for a
# light helicopter at a speed near minimum power.
# Flown coordinated (zero sideslip, the tail rotor keeps the ball centred).
name: bo105_slalom
description: ADS-33E-style slalom, lambda 305 m, amplitude 15 m, 60 kn (Bo105)
aircraft: bo105
period_s: 9.881209503
elements: 61
speed_m_s: 30.866666667      # 60 kn
motion:
  position:
    - line: {direction: [1, 0, 0]}
    - sinusoid: {axis: y, amplitude: 15, cycles: 1}
constraints:
  - type: path
  - type: symmetric_flight
