#include "ifd/maneuvers/files/motion_section.h"

#include <cmath>
#include <utility>
#include <vector>

#include "Eigen/Geometry"
#include "ifd/core/notation.h"
#include "ifd/core/text.h"

namespace ifd {
namespace {

const std::vector<std::string> kMotionKeys = {
    "position", "roll_deg", "heading_deg", "angular_velocity"};

// A vector of a message, "(x, y, z)".
std::string FormatVector(const Eigen::Vector3d& v) {
  return "(" +
         Join({FormatNumber(v[0], 10), FormatNumber(v[1], 10),
               FormatNumber(v[2], 10)}) +
         ")";
}

bool Close(double a, double b, double scale) {
  return std::abs(a - b) <= kPeriodicTolerance * (1.0 + scale);
}

// Where the law `key` is written (the section's mark if nowhere).
YAML::Mark MarkOf(const MotionSection& motion, const std::string& key) {
  const auto it = motion.marks.find(key);
  return it == motion.marks.end() ? YAML::Mark() : it->second;
}

// The trim reference of a file maneuver (docs/maneuvers.md): v = x_dot;
// omega given, or derived as the turn rate of the velocity plus the roll
// rate about it, omega = v x a / |v|^2 + phi_dot v / |v|.
class FileMotion final : public ReferenceMotion {
 public:
  FileMotion(std::shared_ptr<const FileMotionLaws> laws, bool path_prescribed,
             double gravity)
      : laws_(std::move(laws)),
        path_prescribed_(path_prescribed),
        gravity_(gravity) {}

  Eigen::Vector3d Velocity(double t) const override {
    return laws_->position.At(t).rate;
  }
  Eigen::Vector3d AngularVelocity(double t) const override {
    if (laws_->omega) return laws_->omega->At(t).value;
    const VectorSample x = laws_->position.At(t);
    return PathAngularVelocity(
        x.rate, x.acceleration,
        laws_->roll_deg ? laws_->roll_deg->At(t).rate * kDegree : 0.0);
  }
  std::optional<Eigen::Vector3d> Position(double t) const override {
    if (!path_prescribed_) return std::nullopt;
    return laws_->position.At(t).value;
  }
  // The roll law, or the bank that tilts the lift onto the required
  // specific force (CoordinatedRollGuess).
  double RollGuess(double t) const override {
    if (laws_->roll_deg) return laws_->roll_deg->At(t).value * kDegree;
    const VectorSample x = laws_->position.At(t);
    return CoordinatedRollGuess(x.rate, x.acceleration, gravity_);
  }
  std::optional<double> HeadingGuess(double t) const override {
    if (!laws_->heading_deg) return std::nullopt;
    return laws_->heading_deg->At(t).value * kDegree;
  }

 private:
  std::shared_ptr<const FileMotionLaws> laws_;
  bool path_prescribed_;
  double gravity_;
};

// R_3(dpsi): the heading change's turn about the vertical.
Eigen::Matrix3d HeadingTurn(double dpsi) {
  return Eigen::AngleAxisd(dpsi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

void CheckVelocityPeriodic(const MotionSection& motion, double T, double dpsi,
                           YamlReader* r) {
  const VectorSample x0 = motion.laws->position.At(0.0);
  const VectorSample x1 = motion.laws->position.At(T);
  if (dpsi != 0.0) {
    const Eigen::Vector3d turned = HeadingTurn(dpsi) * x0.rate;
    if (!((x1.rate - turned).norm() <=
          kPeriodicTolerance * (1.0 + x0.rate.norm()))) {
      r->Fail(MarkOf(motion, "position"), "motion.position",
              "the velocity does not close up to the heading change: "
              "x_dot(T) = " +
                  FormatVector(x1.rate) + " m/s, x_dot(0) turned by " +
                  FormatNumber(dpsi / kDegree, 10) +
                  " deg = " + FormatVector(turned) + " m/s");
    }
    return;
  }
  if (!((x1.rate - x0.rate).norm() <=
        kPeriodicTolerance * (1.0 + x0.rate.norm()))) {
    r->Fail(
        MarkOf(motion, "position"), "motion.position",
        "the velocity is not periodic: x_dot(0) = " + FormatVector(x0.rate) +
            " m/s, x_dot(T) = " + FormatVector(x1.rate) +
            " m/s (T = " + FormatNumber(T, 10) +
            " s); a maneuver between two trims is posed with boundary: "
            "split (docs/maneuvers.md)");
  }
}

// The path moves by the offset over the period (the offset of the path
// scaled by `amplitude`: the departures' part scales too).
void CheckOffset(const MotionSection& motion, const YamlEntries& top,
                 Eigen::Vector3d offset, double amplitude,
                 const VectorLaw& departures, double T, YamlReader* r) {
  const VectorSample x0 = motion.laws->position.At(0.0);
  const VectorSample x1 = motion.laws->position.At(T);
  if (amplitude != 1.0) {
    const Eigen::Vector3d departure =
        departures.At(T).value - departures.At(0.0).value;
    offset -= (1.0 - amplitude) * departure;
  }
  if (!((x1.value - x0.value - offset).norm() <=
        kPeriodicTolerance * (1.0 + offset.norm()))) {
    r->Fail(top.at("offset_m").key_mark, "offset_m",
            "the path moves by x(T) - x(0) = " +
                FormatVector(Eigen::Vector3d(x1.value - x0.value)) +
                " m over the period, not by the offset " +
                FormatVector(offset) + " m");
  }
}

// The roll and heading laws change by whole turns (the heading by the
// heading change besides), at a periodic rate.
void CheckAnglesClose(const MotionSection& motion, double T, double dpsi,
                      YamlReader* r) {
  for (const char* key : {"roll_deg", "heading_deg"}) {
    const std::optional<ScalarLaw>& law = std::string(key) == "roll_deg"
                                              ? motion.laws->roll_deg
                                              : motion.laws->heading_deg;
    if (!law) continue;
    const ScalarSample a = law->At(0.0), c = law->At(T);
    const double change =
        c.value - a.value -
        (std::string(key) == "heading_deg" ? dpsi / kDegree : 0.0);
    const double turns = std::round(change / 360.0);
    if (!Close(change, 360.0 * turns, 0.0)) {
      r->Fail(MarkOf(motion, key), std::string("motion.") + key,
              "changes by " + FormatNumber(c.value - a.value, 10) +
                  " deg over the period, not " +
                  (std::string(key) == "heading_deg" && dpsi != 0.0
                       ? "the heading change " +
                             FormatNumber(dpsi / kDegree, 10) + " deg plus "
                       : std::string()) +
                  "a multiple of 360 deg: the attitude does not close");
    } else if (!Close(a.rate, c.rate, std::abs(a.rate))) {
      r->Fail(MarkOf(motion, key), std::string("motion.") + key,
              "the rate is not periodic: " + FormatNumber(a.rate, 10) +
                  " deg/s at 0, " + FormatNumber(c.rate, 10) + " deg/s at T");
    }
  }
}

// The attitude a given angular velocity turns through in T (midpoint
// exponentials) must be the identity.
void CheckAngularVelocityCloses(const MotionSection& motion, double T,
                                double dpsi, YamlReader* r) {
  constexpr int kSteps = 4096;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int k = 0; k < kSteps; ++k) {
    const Eigen::Vector3d w =
        motion.laws->omega->At((k + 0.5) * T / kSteps).value * (T / kSteps);
    if (w.norm() > 0) {
      q = Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized())) * q;
    }
  }
  // Against the heading change's turn (the identity without one).
  q = Eigen::Quaterniond(Eigen::AngleAxisd(dpsi, Eigen::Vector3d::UnitZ()))
          .conjugate() *
      q;
  const double angle =
      2.0 * std::atan2(q.vec().norm(), std::abs(q.w())) / kDegree;
  if (!(angle <= 1e-3)) {
    r->Fail(MarkOf(motion, "angular_velocity"), "motion.angular_velocity",
            "turns the attitude by " + FormatNumber(angle, 10) +
                " deg over the period: the attitude does not close");
  }
}

}  // namespace

MotionSection ReadMotion(const YamlEntries& top, const YAML::Mark& top_mark,
                         LawReader* laws) {
  YamlReader& r = *laws->reader();
  MotionSection m;
  YamlEntries motion;
  YAML::Mark motion_mark;
  if (!r.ReadSection(top, top_mark, "", "motion", kMotionKeys, &motion,
                     &motion_mark)) {
    return m;
  }
  m.ok = true;
  YAML::Node node;
  if (r.Find(motion, motion_mark, "motion", "position", &node,
             &m.marks["position"])) {
    m.ok &= laws->ReadLaw(node, m.marks["position"], "motion.position", true,
                          true, nullptr, &m.laws->position);
  } else {
    m.ok = false;
  }
  for (const char* key : {"roll_deg", "heading_deg"}) {
    if (!motion.count(key)) continue;
    ScalarLaw law;
    m.marks[key] = motion.at(key).key_mark;
    m.ok &= laws->ReadLaw(motion.at(key).value, m.marks[key],
                          std::string("motion.") + key, false, false, &law,
                          nullptr);
    (std::string(key) == "roll_deg" ? m.laws->roll_deg : m.laws->heading_deg) =
        law;
  }
  if (motion.count("angular_velocity")) {
    const YamlEntry& entry = motion.at("angular_velocity");
    m.marks["angular_velocity"] = entry.key_mark;
    if (!(entry.value.IsScalar() && entry.value.Scalar() == "derived")) {
      VectorLaw omega;
      m.ok &=
          laws->ReadLaw(entry.value, entry.key_mark, "motion.angular_velocity",
                        true, false, nullptr, &omega);
      m.laws->omega = omega;
    }
  }
  return m;
}

std::optional<Eigen::Vector3d> ReadOffset(const YamlEntries& top,
                                          const YAML::Mark& top_mark,
                                          LawReader* laws) {
  if (!top.count("offset_m")) return std::nullopt;
  Eigen::Vector3d d;
  if (!laws->ReadVector3(top, top_mark, "", "offset_m", &d)) {
    return std::nullopt;
  }
  return d;
}

void CheckMotionPeriodic(const MotionSection& motion, const YamlEntries& top,
                         std::optional<Eigen::Vector3d> offset,
                         double amplitude, const VectorLaw& departures,
                         double T, double dpsi, YamlReader* reader) {
  CheckVelocityPeriodic(motion, T, dpsi, reader);
  if (offset) {
    CheckOffset(motion, top, *offset, amplitude, departures, T, reader);
  }
  CheckAnglesClose(motion, T, dpsi, reader);
  if (motion.laws->omega) {
    CheckAngularVelocityCloses(motion, T, dpsi, reader);
  }
}

MotionLaws ConstraintMotion(const std::shared_ptr<const FileMotionLaws>& laws) {
  MotionLaws m;
  m.position = [laws](double t) { return laws->position.At(t).value; };
  m.velocity = [laws](double t) { return laws->position.At(t).rate; };
  if (laws->roll_deg) {
    m.roll = [laws](double t) { return laws->roll_deg->At(t).value * kDegree; };
  }
  if (laws->heading_deg) {
    m.heading = [laws](double t) {
      return laws->heading_deg->At(t).value * kDegree;
    };
  }
  return m;
}

std::unique_ptr<ReferenceMotion> MakeFileMotion(
    std::shared_ptr<const FileMotionLaws> laws, bool path_prescribed,
    double gravity) {
  return std::make_unique<FileMotion>(std::move(laws), path_prescribed,
                                      gravity);
}

}  // namespace ifd
