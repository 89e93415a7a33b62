#include "ifd/maneuvers/files/end_trims.h"

#include <cmath>
#include <string>
#include <vector>

#include "ifd/core/notation.h"
#include "ifd/core/text.h"
#include "ifd/maneuvers/reference_motion.h"

namespace ifd {
namespace {

const std::vector<std::string> kTrimKeys = {"speed_m_s",   "flight_path_deg",
                                            "heading_deg", "turn_rate_deg_s",
                                            "bank_deg",    "hover"};

// What the laws give at time t, in the keys' units.
struct EndState {
  double speed = 0, flight_path = 0, heading = 0, turn_rate = 0, bank = 0;
  bool heading_defined = false;
};

EndState EndStateAt(const FileMotionLaws& laws, double t, double gravity) {
  const VectorSample x = laws.position.At(t);
  EndState e;
  const Eigen::Vector3d& v = x.rate;
  const Eigen::Vector3d& a = x.acceleration;
  const double horizontal2 = v[0] * v[0] + v[1] * v[1];
  e.speed = v.norm();
  // (+ 0.0: no "-0 deg" in a message)
  e.flight_path = std::atan2(-v[2], std::sqrt(horizontal2)) / kDegree + 0.0;
  if (horizontal2 > 0) {
    e.heading = std::atan2(v[1], v[0]) / kDegree;
    e.turn_rate = (v[0] * a[1] - v[1] * a[0]) / horizontal2 / kDegree;
    e.heading_defined = true;
  } else if (laws.heading_deg) {
    const ScalarSample h = laws.heading_deg->At(t);
    e.heading = h.value;
    e.turn_rate = h.rate;
    e.heading_defined = true;
  }
  e.bank = laws.roll_deg ? laws.roll_deg->At(t).value
                         : CoordinatedRollGuess(v, a, gravity) / kDegree;
  return e;
}

bool Meets(double law, double trim, bool angle) {
  double d = law - trim;
  if (angle) d = std::remainder(d, 360.0);
  return std::abs(d) <= kEndTrimTolerance * (1.0 + std::abs(trim));
}

void CheckEnd(const YamlEntries& top, const YAML::Mark& top_mark,
              const std::string& key, const EndState& at, double t,
              YamlReader* r) {
  YamlEntries spec;
  YAML::Mark mark;
  if (!r->ReadSection(top, top_mark, "", key, kTrimKeys, &spec, &mark)) return;
  if (spec.empty()) {
    r->Fail(mark, key, "an end trim needs at least one of " + Join(kTrimKeys));
    return;
  }
  const std::string when = "t = " + FormatNumber(t, 10) + " s";
  if (spec.count("hover")) {
    const YamlEntry& h = spec.at("hover");
    if (!(h.value.IsScalar() && h.value.Scalar() == "true")) {
      r->Fail(h.key_mark, key + ".hover", "must be true (or left out)");
    } else if (spec.count("speed_m_s") || spec.count("flight_path_deg")) {
      r->Fail(h.key_mark, key + ".hover",
              "a hover has no speed_m_s or flight_path_deg");
    } else if (!(at.speed <= kEndTrimTolerance)) {
      r->Fail(h.key_mark, key + ".hover",
              "the path's speed at " + when + " is " +
                  FormatNumber(at.speed, 10) + " m/s, not a hover");
    }
  }
  const struct {
    const char* name;
    double law;
    bool angle;
    const char* unit;
  } checks[] = {{"speed_m_s", at.speed, false, " m/s"},
                {"flight_path_deg", at.flight_path, false, " deg"},
                {"heading_deg", at.heading, true, " deg"},
                {"turn_rate_deg_s", at.turn_rate, false, " deg/s"},
                {"bank_deg", at.bank, true, " deg"}};
  for (const auto& c : checks) {
    if (!spec.count(c.name)) continue;
    double trim = 0;
    YAML::Mark value_mark;
    if (!r->ReadNumber(spec, mark, key, c.name, &trim, &value_mark)) continue;
    const std::string path = key + "." + c.name;
    const bool heading = std::string(c.name) == "heading_deg" ||
                         std::string(c.name) == "turn_rate_deg_s";
    if (heading && !at.heading_defined) {
      r->Fail(value_mark, path,
              "the path hovers at " + when +
                  " and there is no heading law (motion.heading_deg)");
    } else if (!Meets(c.law, trim, c.angle)) {
      r->Fail(value_mark, path,
              "the laws give " + FormatNumber(c.law, 10) + c.unit + " at " +
                  when + ", not the trim's " + FormatNumber(trim, 10) + c.unit +
                  " (tolerance " + FormatNumber(kEndTrimTolerance) +
                  " relative)");
    }
  }
}

}  // namespace

BoundaryForm ReadBoundary(const YamlEntries& top, const YAML::Mark& top_mark,
                          YamlReader* r) {
  if (!top.count("boundary")) {
    return top.count("end") ? BoundaryForm::kSplit : BoundaryForm::kPeriodic;
  }
  std::string value;
  if (!r->ReadString(top, top_mark, "", "boundary", &value)) {
    return BoundaryForm::kPeriodic;
  }
  for (BoundaryForm form : {BoundaryForm::kPeriodic, BoundaryForm::kSplit,
                            BoundaryForm::kInitialValue}) {
    if (value == BoundaryFormName(form)) return form;
  }
  r->Fail(top.at("boundary").key_mark, "boundary",
          "unknown boundary form '" + value +
              "' (use periodic, split or initial_value)");
  return BoundaryForm::kPeriodic;
}

void CheckEndTrims(const YamlEntries& top, const YAML::Mark& top_mark,
                   const MotionSection& motion, double T, double gravity,
                   YamlReader* r) {
  if (top.count("start")) {
    CheckEnd(top, top_mark, "start", EndStateAt(*motion.laws, 0.0, gravity),
             0.0, r);
  }
  if (top.count("end")) {
    CheckEnd(top, top_mark, "end", EndStateAt(*motion.laws, T, gravity), T, r);
  }
}

}  // namespace ifd
