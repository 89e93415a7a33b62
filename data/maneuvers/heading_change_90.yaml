# A 90 deg heading change of the A-4D at 634 ft/s (193.2432 m/s) and
# 15,000 ft: straight and level for 5 s, a coordinated turn to the right
# whose heading rate rises over a 4 s roll-in to the 60 deg bank turn rate
# g tan(60 deg) / V = 5.036 deg/s, holds, and falls over a 4 s roll-out,
# then straight and level on the new heading (east) to T = 32 s: a
# maneuver between two different trims (docs/method.md section 11). The
# turn lasts 90 / 5.036 + 4 = 21.871 s; the bank follows from the path
# (symmetric_flight: zero sideslip).
name: heading_change_90
description: straight, roll-in to 60 deg bank, turn 90 deg right, roll-out, straight (A-4D)
period_s: 32
elements: 241              # dt = 0.13 s: lambda dt = 1.5 < 2 for the pitch saddle (docs/method.md 11.2)
speed_m_s: aircraft
boundary: split
start: {speed_m_s: 193.2432, flight_path_deg: 0, heading_deg: 0, bank_deg: 0, turn_rate_deg_s: 0}
end: {speed_m_s: 193.2432, flight_path_deg: 0, heading_deg: 90, bank_deg: 0, turn_rate_deg_s: 0}
motion:
  position:
    - turn: {change_deg: 90, start_s: 5, end_s: 26.8708, entry_s: 4}
constraints:
  - type: path               # 3 per node
  - type: symmetric_flight   # zero sideslip: the rudder coordinates
