# The ADS-33E pirouette (ADS-33E-PRF, mission task element "pirouette"):
# from a hover over a point of a circle of radius 30.5 m (100 ft), the
# Bo105 translates once around the circle in 45 s (the "aggressive" time of
# ADS-33E), keeping the nose pointed at the centre. At the constant ground
# speed 2 pi 30.5 / 45 = 4.26 m/s (8.3 kn, sideways to the left of the
# nose) the centripetal acceleration is 0.59 m/s^2 toward the nose: a gentle,
# precise low-speed task whose difficulty is the coordination of all four
# controls, not the loads.
# Flown steadily (no entry and exit hovers) the maneuver is steady in body
# axes, so every node is the same trim, and the path and the heading are
# prescribed: heading 90 deg at the start (the circle goes right from the
# origin along i_1, its centre is at (0, 30.5, 0)) plus one turn.
name: bo105_pirouette
description: ADS-33E pirouette, 30.5 m radius in 45 s, nose on the centre (Bo105)
aircraft: bo105
period_s: 45
elements: 61
speed_m_s: 4.2586033749      # 2 pi 30.5 / 45: the circle's speed
offset_m: [0, 0, 0]
motion:
  position:
    - circle: {direction: right, radius_m: 30.5}
  heading_deg:                 # the nose on the centre
    - polynomial: {coefficients: [90]}
    - ramp: {change: 360}
constraints:
  - type: path                 # 3 per node
  - type: heading              # 1 per node: the tail rotor holds the nose
