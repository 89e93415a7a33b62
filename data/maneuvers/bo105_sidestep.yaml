# A sidestep from hover to hover, after the ADS-33E sidestep and lateral
# reposition tasks: the Bo105 moves D = 30 m (about three rotor diameters)
# to the right at constant heading (nose on i_1), y = D (10 tau^3 -
# 15 tau^4 + 6 tau^5), tau = (t - 2 s) / 10 s, between 2 s of steady hover
# at each end. The peak lateral speed 1.875 D / 10 s = 5.6 m/s (11 kn) and
# acceleration 5.77 D / (10 s)^2 = 1.73 m/s^2 need about 10 deg of bank
# each way: a comfortable low-level repositioning a pilot flies by the
# lateral cyclic with the pedals holding the heading.
# It starts and ends in the same hover trim, v = 0 exactly (the Bo105's
# law holds there, docs/helicopter.md), periodic with a y offset.
name: bo105_sidestep
description: 30 m hover-to-hover sidestep over 10 s, constant heading (Bo105)
aircraft: bo105
period_s: 14
elements: 61
speed_m_s: 5.625             # the peak lateral speed (no term uses V here)
offset_m: [0, 30, 0]
motion:
  position:
    - quintic: {axis: y, amplitude: 30, start_s: 2, end_s: 12}
  heading_deg:               # constant heading
    - polynomial: {coefficients: [0]}
constraints:
  - type: path               # 3 per node
  - type: heading            # 1 per node
