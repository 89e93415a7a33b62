// Aircraft data files (YAML). The format is documented key by key at the top
// of data/aircraft/a4d.yaml and in docs/aircraft.md:
//
//   name: <string>
//   law: linear_derivatives            (the force law; src/model/force_laws.h)
//   mass_kg: <number>
//   inertia_kg_m2: {Ixx: , Iyy: , Izz: , Ixz: }
//   flight_condition: {altitude_m: , airspeed_m_s: , density_kg_m3: }
//   ... the law's own sections; for linear_derivatives:
//   geometry: {wing_area_m2: , span_m: , chord_m: }
//   thrust: {max_thrust_N: }
//   coefficients: {CL0: , CLa: , ... the 23 LinearAeroCoefficients}
//   control_limits: {aileron_deg: [lower, upper], ..., throttle: [0, 1]}
//
// Every key but control_limits (and any of its entries) is required and no
// other key is accepted. All problems found in
// a file are reported together, one per line, each as
//   <source>:<line>: <full.key.path>: <problem>
// (src/io/yaml_reader.h). Numbers must be finite and inside the range where
// the computation is meaningful (bounds below, stated in the messages).
#include "ifd/model/aircraft.h"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "Eigen/Eigenvalues"
#include "glog/logging.h"
#include "ifd/core/input_limits.h"
#include "ifd/core/text.h"

namespace ifd {
namespace {

constexpr double kMinAltitude = 0.0;      // ISA troposphere [m]
constexpr double kMaxAltitude = 11000.0;  // [m]
// Ranges of meaningful values (beyond them the scales of the residuals
// under- or overflow): mass, lengths, speeds, density.
constexpr double kMinMass = 1e-3, kMaxMass = 1e9;      // [kg]
constexpr double kMinLength = 1e-3, kMaxLength = 1e4;  // [m]
constexpr double kMinArea = 1e-6, kMaxArea = 1e8;      // [m^2]
using limits::kMaxSpeed;  // [m/s], the range of --speed too
using limits::kMinSpeed;
constexpr double kMinDensity = 1e-6, kMaxDensity = 1e3;  // [kg/m^3]
constexpr double kMaxForce = 1e12;                       // [N]
// Non-dimensional coefficients: beyond this the forces of any state in the
// speed range overflow the residual scales' meaning.
constexpr double kMaxCoefficient = 1e6;  // |C| [-, per rad]

// A coefficient's key in the file and its member in LinearAeroCoefficients.
struct CoefficientKey {
  const char* name;
  double LinearAeroCoefficients::*member;
};

constexpr CoefficientKey kCoefficientKeys[] = {
    {"CL0", &LinearAeroCoefficients::CL0},
    {"CLa", &LinearAeroCoefficients::CLa},
    {"CLde", &LinearAeroCoefficients::CLde},
    {"CD0", &LinearAeroCoefficients::CD0},
    {"K", &LinearAeroCoefficients::K},
    {"CYb", &LinearAeroCoefficients::CYb},
    {"CYda", &LinearAeroCoefficients::CYda},
    {"CYdr", &LinearAeroCoefficients::CYdr},
    {"Clb", &LinearAeroCoefficients::Clb},
    {"Clp", &LinearAeroCoefficients::Clp},
    {"Clr", &LinearAeroCoefficients::Clr},
    {"Clda", &LinearAeroCoefficients::Clda},
    {"Cldr", &LinearAeroCoefficients::Cldr},
    {"Cm0", &LinearAeroCoefficients::Cm0},
    {"Cma", &LinearAeroCoefficients::Cma},
    {"Cmq", &LinearAeroCoefficients::Cmq},
    {"Cmad", &LinearAeroCoefficients::Cmad},
    {"Cmde", &LinearAeroCoefficients::Cmde},
    {"Cnb", &LinearAeroCoefficients::Cnb},
    {"Cnp", &LinearAeroCoefficients::Cnp},
    {"Cnr", &LinearAeroCoefficients::Cnr},
    {"Cnda", &LinearAeroCoefficients::Cnda},
    {"Cndr", &LinearAeroCoefficients::Cndr},
};
static_assert(sizeof(LinearAeroCoefficients) ==
                  sizeof(kCoefficientKeys) / sizeof(kCoefficientKeys[0]) *
                      sizeof(double),
              "every LinearAeroCoefficients member needs a key in the file");

// Reads a linear-derivatives aircraft document.
bool ReadLinearDocument(const YAML::Node& document, YamlReader* reader,
                        AircraftData* aircraft) {
  std::vector<std::string> allowed = AircraftBodyKeys();
  for (const std::string& key : LinearDerivativesKeys()) {
    allowed.push_back(key);
  }
  YamlEntries root;
  if (!reader->ReadMap(document, document.Mark(), "", allowed, &root)) {
    return false;
  }
  ReadAircraftBody(root, reader, aircraft);
  if (reader->ok() && aircraft->law != "linear_derivatives") {
    reader->Fail(root.at("law").value.Mark(), "law",
                 "'" + aircraft->law +
                     "' is not the linear-derivatives law this reader needs "
                     "(law: linear_derivatives)");
  }
  ReadLinearDerivatives(root, reader, aircraft);
  return reader->ok();
}

}  // namespace

const std::vector<std::string>& AircraftBodyKeys() {
  static const std::vector<std::string> keys = {
      "name", "mass_kg",       "inertia_kg_m2", "flight_condition",
      "law",  "control_limits"};
  return keys;
}

namespace {

// inertia_kg_m2: J_bar from Ixx, Iyy, Izz, Ixz, positive definite.
void ReadInertia(const YamlEntries& root, YamlReader* reader,
                 AircraftBodyData* body) {
  const YAML::Mark root_mark = YAML::Mark::null_mark();
  {
    YamlEntries entries;
    YAML::Mark mark;
    if (reader->ReadSection(root, root_mark, "", "inertia_kg_m2",
                            {"Ixx", "Iyy", "Izz", "Ixz"}, &entries, &mark)) {
      const char* const kKeys[] = {"Ixx", "Iyy", "Izz", "Ixz"};
      double values[4] = {0, 0, 0, 0};
      bool all_read = true;
      for (int k = 0; k < 4; ++k) {
        YAML::Mark value_mark;
        all_read &= reader->ReadNumber(entries, mark, "inertia_kg_m2", kKeys[k],
                                       &values[k], &value_mark);
      }
      if (all_read) {
        Eigen::Matrix3d inertia;
        inertia << values[0], 0.0, -values[3],  //
            0.0, values[1], 0.0,                //
            -values[3], 0.0, values[2];
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(
            inertia, Eigen::EigenvaluesOnly);
        const Eigen::Vector3d eigenvalues = solver.eigenvalues();
        // Positive definite, and not so ill-conditioned (or tiny) that the
        // angular-momentum equations lose their meaning in doubles.
        if (solver.info() != Eigen::Success ||
            !(eigenvalues.minCoeff() > 1e-9 * eigenvalues.maxCoeff()) ||
            !(eigenvalues.minCoeff() >= 1e-9) ||
            !(eigenvalues.maxCoeff() <= 1e15)) {
          reader->Fail(
              mark, "inertia_kg_m2",
              "the inertia matrix J_bar = [[Ixx, 0, -Ixz], [0, Iyy, 0], "
              "[-Ixz, 0, Izz]] is not positive definite within 1e-9 kg m^2 "
              ".. 1e15 kg m^2 (eigenvalues " +
                  FormatNumber(eigenvalues[0], 10) + ", " +
                  FormatNumber(eigenvalues[1], 10) + ", " +
                  FormatNumber(eigenvalues[2], 10) +
                  " kg m^2; it needs Ixx, Iyy, Izz > 0 and "
                  "Ixz^2 < Ixx Izz)");
        } else {
          body->inertia = inertia;
        }
      }
    }
  }
}

// flight_condition: altitude, reference airspeed, density.
void ReadFlightCondition(const YamlEntries& root, YamlReader* reader,
                         AircraftBodyData* body) {
  const YAML::Mark root_mark = YAML::Mark::null_mark();
  {
    YamlEntries entries;
    YAML::Mark mark;
    if (reader->ReadSection(root, root_mark, "", "flight_condition",
                            {"altitude_m", "airspeed_m_s", "density_kg_m3"},
                            &entries, &mark)) {
      double altitude = 0.0;
      YAML::Mark altitude_mark;
      if (reader->ReadNumber(entries, mark, "flight_condition", "altitude_m",
                             &altitude, &altitude_mark)) {
        if (!(altitude >= kMinAltitude && altitude <= kMaxAltitude)) {
          reader->Fail(altitude_mark, "flight_condition.altitude_m",
                       "must be within " + FormatNumber(kMinAltitude, 10) +
                           ".." + FormatNumber(kMaxAltitude, 10) +
                           " m (the ISA troposphere), got " +
                           FormatNumber(altitude, 10));
        } else {
          body->altitude = altitude;
        }
      }
      reader->ReadBounded(entries, mark, "flight_condition", "airspeed_m_s",
                          kMinSpeed, false, &body->airspeed, kMaxSpeed);
      reader->ReadBounded(entries, mark, "flight_condition", "density_kg_m3",
                          kMinDensity, false, &body->density, kMaxDensity);
    }
  }
}

// control_limits (optional): <control key>: [lower, upper] in display units,
// lower < upper, both finite. The keys are resolved against the force law's
// controls when the model is made (ApplyControlLimits).
void ReadControlLimits(const YamlEntries& root, YamlReader* reader,
                       AircraftBodyData* body) {
  const auto it = root.find("control_limits");
  if (it == root.end()) return;
  const YAML::Node& node = it->second.value;
  const YAML::Mark mark = it->second.key_mark;
  if (!node.IsMap() || node.size() == 0) {
    reader->Fail(mark, "control_limits",
                 "must be a mapping of controls to [lower, upper] (e.g. "
                 "throttle: [0, 1], aileron_deg: [-30, 30])");
    return;
  }
  for (const auto& entry : node) {
    const std::string key =
        entry.first.IsScalar() ? entry.first.Scalar() : std::string("?");
    const std::string path = "control_limits." + key;
    const YAML::Mark key_mark = entry.first.Mark();
    const YAML::Node& value = entry.second;
    double bounds[2] = {0, 0};
    bool ok = value.IsSequence() && value.size() == 2;
    for (int k = 0; ok && k < 2; ++k) {
      const YAML::Node item = value[k];
      ok = item.IsScalar() && item.Tag() != "!" &&
           ParseYamlDouble(item.Scalar(), &bounds[k]).empty() &&
           std::abs(bounds[k]) <= kMaxCoefficient;
    }
    if (!ok) {
      reader->Fail(key_mark, path,
                   "must be [lower, upper], two finite plain numbers in the "
                   "control's display unit (deg for angles, a fraction for "
                   "the throttle)");
      continue;
    }
    if (!(bounds[0] < bounds[1])) {
      reader->Fail(key_mark, path,
                   "lower " + FormatNumber(bounds[0], 10) + " >= upper " +
                       FormatNumber(bounds[1], 10) +
                       ": a limit needs lower < upper");
      continue;
    }
    for (const ControlLimitEntry& seen : body->control_limits) {
      if (seen.key == key) {
        reader->Fail(key_mark, path, "is given twice");
        ok = false;
      }
    }
    if (ok)
      body->control_limits.push_back({key, bounds[0], bounds[1], key_mark});
  }
}

}  // namespace

void ReadAircraftBody(const YamlEntries& root, YamlReader* reader,
                      AircraftBodyData* body) {
  const YAML::Mark root_mark = YAML::Mark::null_mark();
  reader->ReadString(root, root_mark, "", "name", &body->name);
  reader->ReadString(root, root_mark, "", "law", &body->law);
  reader->ReadBounded(root, root_mark, "", "mass_kg", kMinMass,
                      /*strict=*/false, &body->mass, kMaxMass);

  ReadInertia(root, reader, body);
  ReadFlightCondition(root, reader, body);
  ReadControlLimits(root, reader, body);
}

const std::vector<std::string>& LinearDerivativesKeys() {
  static const std::vector<std::string> keys = {"geometry", "thrust",
                                                "coefficients"};
  return keys;
}

void ReadLinearDerivatives(const YamlEntries& root, YamlReader* reader,
                           AircraftData* aircraft) {
  const YAML::Mark root_mark = YAML::Mark::null_mark();
  // geometry
  {
    YamlEntries entries;
    YAML::Mark mark;
    if (reader->ReadSection(root, root_mark, "", "geometry",
                            {"wing_area_m2", "span_m", "chord_m"}, &entries,
                            &mark)) {
      reader->ReadBounded(entries, mark, "geometry", "wing_area_m2", kMinArea,
                          false, &aircraft->wing_area, kMaxArea);
      reader->ReadBounded(entries, mark, "geometry", "span_m", kMinLength,
                          false, &aircraft->span, kMaxLength);
      reader->ReadBounded(entries, mark, "geometry", "chord_m", kMinLength,
                          false, &aircraft->chord, kMaxLength);
    }
  }

  // thrust
  {
    YamlEntries entries;
    YAML::Mark mark;
    if (reader->ReadSection(root, root_mark, "", "thrust", {"max_thrust_N"},
                            &entries, &mark)) {
      reader->ReadBounded(entries, mark, "thrust", "max_thrust_N", 0.0,
                          /*strict=*/false, &aircraft->max_thrust, kMaxForce);
    }
  }

  // coefficients
  {
    std::vector<std::string> names;
    for (const CoefficientKey& key : kCoefficientKeys) {
      names.push_back(key.name);
    }
    YamlEntries entries;
    YAML::Mark mark;
    if (reader->ReadSection(root, root_mark, "", "coefficients", names,
                            &entries, &mark)) {
      for (const CoefficientKey& key : kCoefficientKeys) {
        reader->ReadBounded(entries, mark, "coefficients", key.name,
                            -kMaxCoefficient, /*strict=*/false,
                            &(aircraft->coefficients.*key.member),
                            kMaxCoefficient);
      }
    }
  }
}

bool ParseAircraft(const std::string& yaml_text, const std::string& source,
                   AircraftData* aircraft, std::string* error) {
  CHECK(aircraft != nullptr);
  CHECK(error != nullptr);
  YAML::Node document;
  if (!ParseYamlText(yaml_text, source, &document, error)) return false;
  try {
    YamlReader reader(source);
    AircraftData data;
    if (!ReadLinearDocument(document, &reader, &data)) {
      *error = reader.ErrorText();
      return false;
    }
    *aircraft = std::move(data);
    return true;
  } catch (const std::exception& e) {
    *error = source + ": cannot read the aircraft data: " + e.what();
  }
  return false;
}

bool LoadAircraft(const std::string& path, AircraftData* aircraft,
                  std::string* error) {
  CHECK(aircraft != nullptr);
  CHECK(error != nullptr);
  std::string text;
  if (!ReadTextFile(path, "aircraft file", &text, error)) return false;
  return ParseAircraft(text, path, aircraft, error);
}

}  // namespace ifd
