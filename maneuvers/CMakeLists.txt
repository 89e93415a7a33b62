# The maneuver interface, the constraint seam and library, one .h/.cc pair
# per maneuver, the explicit table, and maneuvers read from files (the time
# laws' expressions by muParser, Debian libmuparser-dev).
add_library(ifd_maneuvers
  constraint.cc
  constraints.cc
  maneuver.cc
  maneuver_file.cc
  flight_record.cc
  motion_terms.cc
  straight_roll.cc
  helicoidal_roll.cc
  registry.cc
  specification.cc
)
target_link_libraries(ifd_maneuvers PUBLIC ifd_core PRIVATE muparser)
