#include "ifd/maneuvers/constraints/specification.h"

#include <string>

namespace ifd {
namespace {

double PositionUnit(const Scales& s, double dt) { return s.speed * dt; }
double SpeedUnit(const Scales& s, double) { return s.speed; }
double AngleUnit(const Scales& s, double) { return s.angle; }
double One(const Scales&, double) { return 1.0; }

// wing_axis: e_2 . e_0, the sine of the wing's tilt out of the prescribed
// plane; symmetric_flight: (v . e_2) / V_ref = sin(beta) |v| / V_ref; both
// read as an angle [rad] (small, and |v| ~ V_ref); sideslip: e_2 . lb / (m
// V_ref) - sin(beta) |lb| / (m V_ref), read as an angle [rad] the same way.
const SoftOutputKind kKinds[] = {
    {"path", "m", 1.0, 1.0, &PositionUnit},
    {"altitude", "m", 1.0, 1.0, &PositionUnit},
    {"element_velocity", "m/s", 1.0, 1.0, &SpeedUnit},
    {"roll_angle", "deg", kDegree, kDegree, &AngleUnit},
    {"heading", "deg", kDegree, kDegree, &AngleUnit},
    {"wing_axis", "deg", kDegree, kDegree, &One},
    {"symmetric_flight", "deg", kDegree, kDegree, &One},
    {"fixed_control", "", 1.0, kDegree, &One},
    {"airspeed", "m/s", 1.0, 1.0, &SpeedUnit},
    {"flight_path_angle", "deg", kDegree, kDegree, &AngleUnit},
    {"sideslip", "deg", kDegree, kDegree, &One},
    {"phase", "deg", kDegree, kDegree, &AngleUnit},
    {"pitch_angle", "deg", kDegree, kDegree, &AngleUnit},
};

}  // namespace

const SoftOutputKind* FindSoftOutputKind(const std::string& type) {
  for (const SoftOutputKind& kind : kKinds) {
    if (type == kind.type) return &kind;
  }
  return nullptr;
}

std::string SoftOutputTypes() {
  std::string list;
  for (const SoftOutputKind& kind : kKinds) {
    list += (list.empty() ? "" : ", ") + std::string(kind.type);
  }
  return list;
}

}  // namespace ifd
