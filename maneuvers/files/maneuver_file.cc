#include "ifd/maneuvers/files/maneuver_file.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "glog/logging.h"
#include "ifd/core/input_limits.h"
#include "ifd/core/notation.h"
#include "ifd/core/text.h"
#include "ifd/io/data_paths.h"
#include "ifd/io/yaml_reader.h"
#include "ifd/maneuvers/constraints/specification.h"
#include "ifd/maneuvers/files/constraint_reader.h"
#include "ifd/maneuvers/files/end_trims.h"
#include "ifd/maneuvers/files/law_reader.h"
#include "ifd/maneuvers/files/motion_section.h"
#include "ifd/maneuvers/files/specification_reader.h"

namespace ifd {
namespace {

const std::vector<std::string> kTopKeys = {
    "name", "description", "aircraft", "period_s", "period_guess_s", "elements",
    "speed_m_s", "offset_m", "motion", "constraints",
    // The ends (docs/maneuvers.md, "Maneuvers between two trims").
    "boundary", "start", "end", "heading_change_deg",
    // The specification (docs/maneuvers.md, "Limits and the soft form").
    "limits", "form", "regularization", "regularization_rate"};

// aircraft: a plain name of a shipped aircraft file, nothing outside the
// folder; *path its file.
void ReadAircraftKey(const YamlEntries& top, const YAML::Mark& mark,
                     YamlReader* r, std::string* name, std::string* path) {
  if (!top.count("aircraft") ||
      !r->ReadString(top, mark, "", "aircraft", name)) {
    return;
  }
  const std::string& a = *name;
  const std::filesystem::path file = DataPath("aircraft/" + a + ".yaml");
  std::error_code ec;
  if (a.empty() || a.find_first_of("/\\.") != std::string::npos) {
    r->Fail(top.at("aircraft").key_mark, "aircraft",
            "must be the name of a shipped aircraft file (e.g. bo105 for "
            "data/aircraft/bo105.yaml), got '" +
                a + "'");
  } else if (!std::filesystem::is_regular_file(file, ec)) {
    r->Fail(top.at("aircraft").key_mark, "aircraft",
            "no shipped aircraft '" + a + "' (" + file.string() +
                " does not exist)");
  } else {
    *path = file.string();
  }
}

// The period: seconds, or "unknown" with a first guess (period_guess_s).
void ReadPeriod(const YamlEntries& top, const YAML::Mark& mark, YamlReader* r,
                double* period, bool* unknown) {
  YAML::Node node;
  YAML::Mark period_mark;
  if (r->Find(top, mark, "", "period_s", &node, &period_mark) &&
      node.IsScalar() && node.Scalar() == "unknown") {
    *unknown = true;
    if (!top.count("period_guess_s")) {
      r->Fail(period_mark, "period_s",
              "an unknown period needs a first guess, period_guess_s");
    } else {
      r->ReadBounded(top, mark, "", "period_guess_s", limits::kMinPeriod, false,
                     period, limits::kMaxPeriod);
    }
    return;
  }
  r->ReadBounded(top, mark, "", "period_s", limits::kMinPeriod, false, period,
                 limits::kMaxPeriod);
  if (top.count("period_guess_s")) {
    r->Fail(top.at("period_guess_s").key_mark, "period_guess_s",
            "a first guess is for an unknown period (period_s: unknown); "
            "the period here is given");
  }
}

// elements: an odd whole number in [3, kMaxElements]; a two-point
// maneuver's any whole number in [2, kMaxElements].
void ReadElements(const YamlEntries& top, const YAML::Mark& mark, YamlReader* r,
                  bool periodic, int* n) {
  double elements = 0;
  YAML::Mark elements_mark;
  if (!r->ReadNumber(top, mark, "", "elements", &elements, &elements_mark)) {
    return;
  }
  if (!periodic) {
    if (!(elements >= 2 && elements <= limits::kMaxElements &&
          elements == std::floor(elements))) {
      r->Fail(elements_mark, "elements",
              "must be a whole number in [2, " +
                  std::to_string(limits::kMaxElements) + "], got " +
                  FormatNumber(elements, 10));
    } else {
      *n = static_cast<int>(elements);
    }
    return;
  }
  if (!(elements >= 3 && elements <= limits::kMaxElements &&
        elements == std::floor(elements) &&
        static_cast<int>(elements) % 2 == 1)) {
    r->Fail(elements_mark, "elements",
            "must be an odd whole number in [3, " +
                std::to_string(limits::kMaxElements) + "], got " +
                FormatNumber(elements, 10) +
                " (an even n makes the periodic problem singular, "
                "docs/method.md section 4.1)");
  } else {
    *n = static_cast<int>(elements);
  }
}

// The reference speed: a number, or "aircraft" (its file's airspeed).
double ReadReferenceSpeed(const AircraftModel& aircraft, const YamlEntries& top,
                          const YAML::Mark& top_mark, YamlReader* r) {
  double V = aircraft.reference_speed();
  YAML::Node node;
  if (r->Find(top, top_mark, "", "speed_m_s", &node) &&
      !(node.IsScalar() && node.Scalar() == "aircraft")) {
    r->ReadBounded(top, top_mark, "", "speed_m_s", limits::kMinSpeed, false, &V,
                   limits::kMaxSpeed);
  }
  return V;
}

// heading_change_deg: a periodic maneuver up to a turn about the vertical
// (docs/method.md section 11.6), 0 without the key. Not 180 deg (mod 360):
// singular; not with a two-point boundary.
double ReadHeadingChange(const YamlEntries& top, const YAML::Mark& mark,
                         bool periodic, YamlReader* r) {
  if (!top.count("heading_change_deg")) return 0.0;
  double dpsi = 0;
  YAML::Mark value_mark;
  if (!r->ReadNumber(top, mark, "", "heading_change_deg", &dpsi, &value_mark)) {
    return 0.0;
  }
  if (!periodic) {
    r->Fail(value_mark, "heading_change_deg",
            "a heading change closes a periodic maneuver in the turned frame; "
            "a maneuver between two trims has its own ends (boundary: "
            "periodic, or leave the key out)");
    return 0.0;
  }
  const std::string singular = HeadingChangeSingularity(dpsi * kDegree);
  if (!singular.empty()) {
    r->Fail(value_mark, "heading_change_deg",
            FormatNumber(dpsi, 10) + " deg: " + singular);
    return 0.0;
  }
  return dpsi;
}

}  // namespace

std::unique_ptr<ManeuverFile> ManeuverFile::Load(const std::string& path,
                                                 std::string* error) {
  std::string text;
  if (!ReadTextFile(path, "maneuver file", &text, error)) return nullptr;
  return Parse(text, path, std::filesystem::path(path).parent_path().string(),
               error);
}

std::unique_ptr<ManeuverFile> ManeuverFile::Parse(const std::string& text,
                                                  const std::string& source,
                                                  const std::string& directory,
                                                  std::string* error) {
  std::unique_ptr<ManeuverFile> file(new ManeuverFile());
  file->source_ = source;
  file->directory_ = directory;
  if (!ParseYamlText(text, source, &file->document_, error)) return nullptr;
  YamlReader r(source);
  YamlEntries top;
  const YAML::Mark mark = file->document_.Mark();
  if (r.ReadMap(file->document_, mark, "", kTopKeys, &top)) {
    r.ReadString(top, mark, "", "name", &file->name_);
    if (top.count("description")) {
      r.ReadString(top, mark, "", "description", &file->description_);
    }
    ReadAircraftKey(top, mark, &r, &file->aircraft_, &file->aircraft_path_);
    ReadPeriod(top, mark, &r, &file->period_, &file->period_unknown_);
    file->boundary_ = ReadBoundary(top, mark, &r);
    if (file->boundary_ != BoundaryForm::kPeriodic && file->period_unknown_) {
      r.Fail(top.at("period_s").key_mark, "period_s",
             "a maneuver between two trims (boundary: " +
                 std::string(BoundaryFormName(file->boundary_)) +
                 ") has a known duration; an unknown period is for periodic "
                 "maneuvers");
    }
    ReadElements(top, mark, &r, file->periodic(), &file->elements_);
  }
  if (!r.ok()) {
    *error = r.ErrorText();
    return nullptr;
  }
  return file;
}

std::unique_ptr<Maneuver> ManeuverFile::Make(const AircraftModel& aircraft,
                                             double period, std::string* error,
                                             double amplitude) const {
  CHECK(amplitude >= 0.0 && amplitude <= 1.0) << amplitude;
  const double T = period > 0 ? period : period_;
  YamlReader r(source_);
  YamlEntries top;
  const YAML::Mark top_mark = document_.Mark();
  CHECK(r.ReadMap(document_, top_mark, "", kTopKeys, &top));  // as in Parse
  const double V = ReadReferenceSpeed(aircraft, top, top_mark, &r);
  LawReader laws(&r, T, V, directory_, amplitude);
  const MotionSection motion = ReadMotion(top, top_mark, &laws);
  const std::optional<Eigen::Vector3d> offset =
      ReadOffset(top, top_mark, &laws);
  Specification spec;
  int regularized = 0;
  ReadSpecification(aircraft, top, top_mark, &r, &spec, &regularized);
  FileConstraints constraints;
  ReadConstraints(aircraft, top, top_mark, ConstraintMotion(motion.laws),
                  source_, &laws, &constraints, &spec);
  // The checks that evaluate the laws, where the motion is sound.
  if (motion.ok) CheckConstraintLaws(constraints, T, periodic(), &r);
  if (r.ok() && !constraints.constraints.empty()) {
    CheckEquationCount(constraints, aircraft, spec, regularized,
                       period_unknown_, periodic(), &r);
  }
  const double dpsi = ReadHeadingChange(top, top_mark, periodic(), &r);
  if (motion.ok && periodic()) {
    CheckMotionPeriodic(motion, top, offset, amplitude, laws.departures(), T,
                        dpsi * kDegree, &r);
  }
  if (!periodic() && top.count("offset_m")) {
    r.Fail(top.at("offset_m").key_mark, "offset_m",
           "a maneuver between two trims has no offset: its path gives both "
           "ends (the offset is x(T) - x(0) of a periodic maneuver)");
  }
  // The end trims are the full maneuver's (a continuation's intermediate
  // amplitudes move the ends of a two-point path with its departures).
  if (motion.ok && amplitude == 1.0) {
    CheckEndTrims(top, top_mark, motion, T, aircraft.body().gravity, &r);
  }
  if (!r.ok()) {
    *error = r.ErrorText();
    return nullptr;
  }
  auto maneuver = std::make_unique<Maneuver>(
      name_, T,
      MakeFileMotion(motion.laws, constraints.path_prescribed,
                     aircraft.body().gravity));
  maneuver->SetPeriodUnknown(period_unknown_);
  maneuver->set_boundary(boundary_);
  maneuver->set_heading_change(dpsi * kDegree);
  for (std::unique_ptr<Constraint>& c : constraints.constraints) {
    maneuver->AddConstraint(std::move(c));
  }
  maneuver->set_specification(spec);
  return maneuver;
}

bool ManeuverFile::HasDepartures() const {
  const YAML::Node motion = document_["motion"];
  if (!motion.IsMap() || !motion["position"].IsSequence()) return false;
  for (const YAML::Node& term : motion["position"]) {
    if (!term.IsMap() || term.size() != 1) continue;
    const std::string type = term.begin()->first.as<std::string>();
    if (type != "line" && type != "helix" && type != "circle" &&
        type != "turn") {
      return true;
    }
  }
  return false;
}

std::string ShippedManeuverFile(const std::string& name) {
  // Only plain names: no path outside the folder.
  if (name.empty() || name.find_first_of("/\\.") != std::string::npos) {
    return "";
  }
  // The installed (or build-tree) data, as for the aircraft files.
  const std::filesystem::path path = DataPath("maneuvers/" + name + ".yaml");
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) ? path.string() : "";
}

}  // namespace ifd
