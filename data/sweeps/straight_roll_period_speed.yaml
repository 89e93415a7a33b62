# Sweep file: the paper's straight roll (a 360 deg roll on a straight level
# path) of the A-4D over the roll period and the airspeed: 19 x 11 = 209
# cases. Run (about a minute on 2 cores):
#   build/bin/ifd --sweep=data/sweeps/straight_roll_period_speed.yaml \
#     --validate=false --output_dir=out/sweep
#
# ---------------------------------------------------------------------------
# FORMAT (this file is the format reference; src/sweep_spec.h reads it)
# ---------------------------------------------------------------------------
#   name        optional, for titles
#   maneuver    a registered maneuver (ifd --help lists them), else the
#               name of a shipped maneuver file (data/maneuvers/NAME.yaml,
#               e.g. hurdle_hop), as --maneuver finds it
#   maneuver_file   instead of maneuver: a maneuver file (docs/maneuvers.md),
#               relative to this file, or a shipped file's plain name
#               (maneuver_file: straight_roll is the file form of the C++
#               straight_roll); give exactly one of the two
#   aircraft    optional aircraft file, relative to this file; default:
#               the --aircraft flag
#   elements    optional fixed number of elements (odd); default: the
#   period      maneuver's; optional fixed period [s]
#   vary        the parameters swept, combined as a Cartesian product in the
#               order written (the last one varies fastest); each a list
#               [a, b, ...], {from, to, step} or {from, to, count}:
#                 period                 [s]
#                 elements               (odd integers)
#                 aircraft.<key.path>    any numeric key of the aircraft
#                                        file, e.g. aircraft.mass_kg
#                 maneuver.<key.path>    any numeric key of the maneuver
#                                        file (a file maneuver only), e.g.
#                   maneuver.period_s, maneuver.speed_m_s (where it is a
#                   number), maneuver.offset_m[0],
#                   maneuver.motion.position[1].cosine_bump.amplitude
#               A key path is the one the loaders print in their messages:
#               keys joined by dots, list items [k] counted from 0. The
#               file's number at that key is replaced by the case's value
#               and the file loaded as usual (a value the loader refuses
#               makes that case a failure with the loader's message); a key
#               the file does not have, or that is not a plain number there,
#               is refused before any solve. maneuver.period_s and
#               maneuver.elements set the case's period and n; they are
#               refused together with period / elements.
#   cases       optional list of explicit cases after the product, each a
#               mapping of parameters to values, e.g.
#                 - {period: 6, aircraft.mass_kg: 9000}
#               (in a flow mapping {...} a key with [k] must be quoted:
#                 - {"maneuver.motion.position[1].cosine_bump.end_s": 8})
#   limits      reference limits of the controls for the feasibility map,
#               in display units: a number L for +-L, [lower, upper] for a
#               range; a fraction control (the throttle) defaults to [0, 1].
#               A control's use is max|control| / L (for the throttle
#               max / 1; below 0 it counts 1 + the excess).
#
# The reference limits below are ours, typical of a fighter of the A-4's
# class (not from its data, which gives no deflection limits): aileron
# +-25 deg, elevator +-25 deg, rudder +-30 deg, throttle [0, 1] of T_max.

name: straight_roll_period_speed
maneuver: straight_roll
aircraft: ../aircraft/a4d.yaml
elements: 61

vary:
  period: {from: 3, to: 12, step: 0.5}
  aircraft.flight_condition.airspeed_m_s: {from: 150, to: 230, step: 8}

limits:
  aileron: 25
  elevator: 25
  rudder: 30
  throttle: [0, 1]
