# The 90 deg heading change of heading_change_90.yaml posed as a periodic
# maneuver in the turned frame (docs/method.md section 11.6): node n+1 is
# node 1 turned by 90 deg about the vertical, in attitude and momenta
# (heading_change_deg), instead of two trims at the ends. Straight and level
# for 5 s, a coordinated turn to the right at the 60 deg bank rate
# (5.036 deg/s) with 4 s roll-in and roll-out, straight and level on the new
# heading to T = 32 s. (A 180 deg change cannot be posed so: it is
# singular, and reversal_180.yaml is between two trims.)
name: heading_change_90_periodic
description: the 90 deg heading change, periodic up to the turn (A-4D)
period_s: 32
elements: 241              # odd; dt = 0.13 s: lambda dt = 1.5 < 2 (docs/method.md 11.2)
speed_m_s: aircraft
heading_change_deg: 90
motion:
  position:
    - turn: {change_deg: 90, start_s: 5, end_s: 26.8708, entry_s: 4}
constraints:
  - type: path               # 3 per node
  - type: symmetric_flight   # zero sideslip: the rudder coordinates
