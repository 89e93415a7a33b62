# A hurdle-hop: the Bo105 at 60 kn (30.867 m/s) clears a 15 m (50 ft)
# obstacle by a cosine bump in altitude, h(tau) = (H/2)(1 - cos 2 pi tau)
# with H = 15 m, tau = t / t_m, t_m = 10 s (309 m of ground), and is back
# at the same height and speed. The vertical acceleration (H/2)(2 pi / t_m)^2
# = 2.96 m/s^2 at most swings the load factor between 1.30 (pulling up at
# the start and the end) and 0.70 (over the top), and the peak climb rate
# is 4.7 m/s (930 ft/min): a brisk but ordinary nap-of-the-earth hop.
# Flown coordinated (zero sideslip).
name: bo105_hurdle_hop
description: 15 m cosine bump in altitude over 10 s at 60 kn (Bo105)
aircraft: bo105
period_s: 10
elements: 61
speed_m_s: 30.866666667      # 60 kn
motion:
  position:
    - line: {direction: [1, 0, 0]}
    - cosine_bump: {axis: z, amplitude: -15, start_s: 0, end_s: 10}   # up
constraints:
  - type: path
  - type: symmetric_flight
