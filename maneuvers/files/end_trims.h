// The ends of a maneuver file (docs/maneuvers.md, "Maneuvers between two
// trims"): the top-level `boundary` (periodic, split or initial_value) and
// the trim specifications `start` and `end` that the laws must meet at
// t = 0 and t = T.
#ifndef IFD_MANEUVERS_FILES_END_TRIMS_H_
#define IFD_MANEUVERS_FILES_END_TRIMS_H_

#include "ifd/io/yaml_reader.h"
#include "ifd/maneuvers/files/motion_section.h"
#include "ifd/maneuvers/maneuver.h"

namespace ifd {

// `boundary:` periodic | split | initial_value; without it split where an
// `end` trim is given, periodic otherwise.
BoundaryForm ReadBoundary(const YamlEntries& top, const YAML::Mark& top_mark,
                          YamlReader* r);

// The trims `start` (t = 0) and `end` (t = T), each a mapping of any of
//   speed_m_s        |x_dot|
//   flight_path_deg  gamma = atan2(-z_dot, |(x_dot, y_dot)|) (up positive)
//   heading_deg      atan2(y_dot, x_dot) (the heading law where hovering)
//   turn_rate_deg_s  the rate of that heading
//   bank_deg         the roll law, or without one the coordinated bank
//   hover            true: x_dot = 0
// checked against the motion's laws to kEndTrimTolerance (relative, and
// absolute in the key's unit); a mismatch names the file, line and key.
constexpr double kEndTrimTolerance = 1e-6;
void CheckEndTrims(const YamlEntries& top, const YAML::Mark& top_mark,
                   const MotionSection& motion, double T, double gravity,
                   YamlReader* r);

}  // namespace ifd

#endif  // IFD_MANEUVERS_FILES_END_TRIMS_H_
