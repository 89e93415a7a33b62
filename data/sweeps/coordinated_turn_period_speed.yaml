# Sweep file: the shipped coordinated turn (data/maneuvers/coordinated_turn.yaml,
# a 360 deg level turn at zero sideslip on a circle of radius V T / (2 pi))
# of the A-4D over the turn's period, a key of the maneuver file, and the
# airspeed, a key of the aircraft file (the maneuver's speed_m_s is
# `aircraft`, so the turn is flown at it): 15 x 6 = 90 cases. The bank the
# turn needs is atan(2 pi V / (g T)), from 50 deg (T = 80 s, 150 m/s) to
# 81 deg (T = 24 s, 230 m/s). Run (a few seconds on 2 cores):
#   build/bin/ifd --sweep=data/sweeps/coordinated_turn_period_speed.yaml \
#     --validate=false --output_dir=out/turn
# The format is documented in straight_roll_period_speed.yaml.

name: coordinated_turn_period_speed
maneuver: coordinated_turn   # no C++ maneuver of that name: the shipped file
aircraft: ../aircraft/a4d.yaml

vary:
  maneuver.period_s: {from: 24, to: 80, step: 4}
  aircraft.flight_condition.airspeed_m_s: {from: 150, to: 230, step: 16}

limits:                      # as in straight_roll_period_speed.yaml
  aileron: 25
  elevator: 25
  rudder: 30
  throttle: [0, 1]
