// Reader of the helicopter law's sections (format at the head of
// data/aircraft/bo105.yaml). Same strictness as the linear-derivatives
// reader (src/model/aircraft.cc): every key required, no other key accepted,
// finite plain numbers inside the stated ranges, all problems reported
// together as <source>:<line>: <full.key.path>: <problem>.
#include "ifd/model/helicopter_data.h"

#include <cmath>
#include <sstream>
#include <utility>

#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/core/text.h"

namespace ifd {
namespace {

// Ranges of meaningful values (beyond them the law or its scales lose their
// meaning in doubles, or the model its validity): the helicopter's own, not
// those of the fixed-wing reader (src/model/aircraft.cc).
namespace range {
constexpr double kMinLength = 1e-3, kMaxLength = 1e3;  // [m]
constexpr double kMaxOffset = 1e2;                     // cg offsets [m]
constexpr double kMaxArea = 1e4;                       // [m^2]
constexpr double kMinSpeed = 1e-2, kMaxSpeed = 1e4;    // [m/s], [rad/s]
constexpr double kMaxSlope = 20.0;                     // lift slopes [1/rad]
constexpr double kMaxAngle = 0.5;                      // |angles| [rad]
constexpr double kMaxCoefficient = 1e9;                // [N], [N m]
constexpr double kMaxInertia = 1e9;                    // [kg m^2]
}  // namespace range

// An integer in [lower, upper].
void ReadInteger(YamlReader* reader, const YamlEntries& entries,
                 const YAML::Mark& map_mark, const std::string& path,
                 const std::string& key, int lower, int upper, int* value) {
  double read = 0.0;
  YAML::Mark mark;
  if (!reader->ReadNumber(entries, map_mark, path, key, &read, &mark)) return;
  if (!(read >= lower && read <= upper && read == std::floor(read))) {
    reader->Fail(mark, JoinKeyPath(path, key),
                 "must be an integer in " + std::to_string(lower) + ".." +
                     std::to_string(upper) + ", got " + FormatNumber(read, 10));
    return;
  }
  *value = static_cast<int>(read);
}

// A number in [-bound, bound].
void ReadSigned(YamlReader* reader, const YamlEntries& entries,
                const YAML::Mark& map_mark, const std::string& path,
                const std::string& key, double bound, double* value) {
  reader->ReadBounded(entries, map_mark, path, key, -bound, false, value,
                      bound);
}

void ReadMainRotor(const YamlEntries& root, YamlReader* reader,
                   MainRotorData* rotor) {
  const std::string path = "main_rotor";
  YamlEntries e;
  YAML::Mark mark;
  if (!reader->ReadSection(
          root, YAML::Mark::null_mark(), "", path,
          {"radius_m", "rotor_speed_rad_s", "blades", "chord_m", "twist_rad",
           "lift_slope_per_rad", "profile_drag_d0", "profile_drag_d2",
           "flap_inertia_kg_m2", "flap_stiffness_N_m_per_rad", "shaft_tilt_deg",
           "hub_height_m", "cg_ahead_of_hub_m", "inflow", "azimuth_points",
           "radial_points"},
          &e, &mark)) {
    return;
  }
  reader->ReadBounded(e, mark, path, "radius_m", range::kMinLength, false,
                      &rotor->radius, range::kMaxLength);
  reader->ReadBounded(e, mark, path, "rotor_speed_rad_s", range::kMinSpeed,
                      false, &rotor->rotor_speed, range::kMaxSpeed);
  ReadInteger(reader, e, mark, path, "blades", 3, 12, &rotor->blades);
  reader->ReadBounded(e, mark, path, "chord_m", range::kMinLength, false,
                      &rotor->chord, range::kMaxLength);
  ReadSigned(reader, e, mark, path, "twist_rad", range::kMaxAngle,
             &rotor->twist);
  reader->ReadBounded(e, mark, path, "lift_slope_per_rad", 0.1, false,
                      &rotor->lift_slope, range::kMaxSlope);
  reader->ReadBounded(e, mark, path, "profile_drag_d0", 0.0, false,
                      &rotor->drag_d0, 1.0);
  reader->ReadBounded(e, mark, path, "profile_drag_d2", 0.0, false,
                      &rotor->drag_d2, 1e4);
  reader->ReadBounded(e, mark, path, "flap_inertia_kg_m2", 1e-3, false,
                      &rotor->flap_inertia, range::kMaxInertia);
  reader->ReadBounded(e, mark, path, "flap_stiffness_N_m_per_rad", 0.0, false,
                      &rotor->flap_stiffness, 1e12);
  double tilt_deg = 0.0;
  reader->ReadBounded(e, mark, path, "shaft_tilt_deg", -20.0, false, &tilt_deg,
                      20.0);
  rotor->shaft_tilt = tilt_deg * kDegree;
  ReadSigned(reader, e, mark, path, "hub_height_m", range::kMaxOffset,
             &rotor->hub_height);
  ReadSigned(reader, e, mark, path, "cg_ahead_of_hub_m", range::kMaxOffset,
             &rotor->cg_ahead_of_hub);
  std::string inflow;
  if (reader->ReadString(e, mark, path, "inflow", &inflow)) {
    if (inflow == "uniform") {
      rotor->inflow = InflowModel::kUniform;
    } else if (inflow == "linear_gradient") {
      rotor->inflow = InflowModel::kLinearGradient;
    } else {
      reader->Fail(
          e.at("inflow").value.Mark(), path + ".inflow",
          "must be 'uniform' or 'linear_gradient', got '" + inflow + "'");
    }
  }
  ReadInteger(reader, e, mark, path, "azimuth_points", 8, 720,
              &rotor->azimuth_points);
  ReadInteger(reader, e, mark, path, "radial_points", 3, 64,
              &rotor->radial_points);
}

void ReadTailRotor(const YamlEntries& root, YamlReader* reader,
                   TailRotorData* rotor) {
  const std::string path = "tail_rotor";
  YamlEntries e;
  YAML::Mark mark;
  if (!reader->ReadSection(
          root, YAML::Mark::null_mark(), "", path,
          {"radius_m", "blades", "chord_m", "rotor_speed_rad_s",
           "lift_slope_per_rad", "profile_drag_d0", "arm_m", "height_m"},
          &e, &mark)) {
    return;
  }
  reader->ReadBounded(e, mark, path, "radius_m", range::kMinLength, false,
                      &rotor->radius, range::kMaxLength);
  ReadInteger(reader, e, mark, path, "blades", 2, 12, &rotor->blades);
  reader->ReadBounded(e, mark, path, "chord_m", range::kMinLength, false,
                      &rotor->chord, range::kMaxLength);
  reader->ReadBounded(e, mark, path, "rotor_speed_rad_s", range::kMinSpeed,
                      false, &rotor->rotor_speed, range::kMaxSpeed);
  reader->ReadBounded(e, mark, path, "lift_slope_per_rad", 0.1, false,
                      &rotor->lift_slope, range::kMaxSlope);
  reader->ReadBounded(e, mark, path, "profile_drag_d0", 0.0, false,
                      &rotor->drag_d0, 1.0);
  ReadSigned(reader, e, mark, path, "arm_m", range::kMaxOffset, &rotor->arm);
  ReadSigned(reader, e, mark, path, "height_m", range::kMaxOffset,
             &rotor->height);
}

// A polynomial section {c0: , c1: , c2: , c3: } of `fuselage`.
void ReadPolynomial(const YamlEntries& parent, const YAML::Mark& parent_mark,
                    YamlReader* reader, const std::string& key,
                    double* coefficients) {
  const std::string path = "fuselage";
  YamlEntries e;
  YAML::Mark mark;
  if (!reader->ReadSection(parent, parent_mark, path, key,
                           {"c0", "c1", "c2", "c3"}, &e, &mark)) {
    return;
  }
  const char* const kKeys[] = {"c0", "c1", "c2", "c3"};
  for (int k = 0; k < 4; ++k) {
    ReadSigned(reader, e, mark, JoinKeyPath(path, key), kKeys[k],
               range::kMaxCoefficient, &coefficients[k]);
  }
}

void ReadFuselage(const YamlEntries& root, YamlReader* reader,
                  FuselageData* fuselage) {
  const std::string path = "fuselage";
  YamlEntries e;
  YAML::Mark mark;
  if (!reader->ReadSection(root, YAML::Mark::null_mark(), "", path,
                           {"reference_speed_m_s", "reference_density_kg_m3",
                            "X_N", "Z_N", "M_N_m", "Y_N", "N_N_m_per_rad"},
                           &e, &mark)) {
    return;
  }
  reader->ReadBounded(e, mark, path, "reference_speed_m_s", range::kMinSpeed,
                      false, &fuselage->reference_speed, range::kMaxSpeed);
  reader->ReadBounded(e, mark, path, "reference_density_kg_m3", 1e-6, false,
                      &fuselage->reference_density, 1e3);
  ReadPolynomial(e, mark, reader, "X_N", fuselage->x);
  ReadPolynomial(e, mark, reader, "Z_N", fuselage->z);
  ReadPolynomial(e, mark, reader, "M_N_m", fuselage->m);
  ReadPolynomial(e, mark, reader, "Y_N", fuselage->y);
  ReadSigned(reader, e, mark, path, "N_N_m_per_rad", range::kMaxCoefficient,
             &fuselage->n_beta);
}

void ReadSurface(const YamlEntries& root, YamlReader* reader,
                 const std::string& path, bool has_height,
                 SurfaceData* surface) {
  std::vector<std::string> keys = {"area_m2", "incidence_rad",
                                   "lift_slope_per_rad", "arm_m"};
  if (has_height) keys.push_back("height_m");
  YamlEntries e;
  YAML::Mark mark;
  if (!reader->ReadSection(root, YAML::Mark::null_mark(), "", path, keys, &e,
                           &mark)) {
    return;
  }
  reader->ReadBounded(e, mark, path, "area_m2", 0.0, false, &surface->area,
                      range::kMaxArea);
  ReadSigned(reader, e, mark, path, "incidence_rad", range::kMaxAngle,
             &surface->incidence);
  reader->ReadBounded(e, mark, path, "lift_slope_per_rad", 0.0, false,
                      &surface->lift_slope, range::kMaxSlope);
  ReadSigned(reader, e, mark, path, "arm_m", range::kMaxOffset, &surface->arm);
  if (has_height) {
    ReadSigned(reader, e, mark, path, "height_m", range::kMaxOffset,
               &surface->height);
  }
}

}  // namespace

std::vector<ControlInfo> HelicopterControls() {
  return {{"collective", "rad", "deg", kDegree},
          {"longitudinal_cyclic", "rad", "deg", kDegree},
          {"lateral_cyclic", "rad", "deg", kDegree},
          {"tail_rotor_collective", "rad", "deg", kDegree}};
}

const std::vector<std::string>& HelicopterKeys() {
  static const std::vector<std::string> keys = {"main_rotor", "tail_rotor",
                                                "fuselage", "tailplane", "fin"};
  return keys;
}

void ReadHelicopterData(const YamlEntries& root, YamlReader* reader,
                        HelicopterData* data) {
  ReadMainRotor(root, reader, &data->main_rotor);
  ReadTailRotor(root, reader, &data->tail_rotor);
  ReadFuselage(root, reader, &data->fuselage);
  ReadSurface(root, reader, "tailplane", /*has_height=*/false,
              &data->tailplane);
  ReadSurface(root, reader, "fin", /*has_height=*/true, &data->fin);
}

bool LoadHelicopter(const std::string& path, HelicopterData* data,
                    std::string* error) {
  CHECK(data != nullptr);
  CHECK(error != nullptr);
  std::string text;
  if (!ReadTextFile(path, "aircraft file", &text, error)) return false;
  YAML::Node document;
  if (!ParseYamlText(text, path, &document, error)) return false;
  try {
    YamlReader reader(path);
    std::vector<std::string> allowed = AircraftBodyKeys();
    allowed.insert(allowed.end(), HelicopterKeys().begin(),
                   HelicopterKeys().end());
    YamlEntries root;
    if (!reader.ReadMap(document, document.Mark(), "", allowed, &root)) {
      *error = reader.ErrorText();
      return false;
    }
    HelicopterData read;
    ReadAircraftBody(root, &reader, &read);
    if (reader.ok() && read.law != "helicopter_quasi_steady") {
      reader.Fail(root.at("law").value.Mark(), "law",
                  "'" + read.law +
                      "' is not the helicopter law this reader needs "
                      "(law: helicopter_quasi_steady)");
    }
    ReadHelicopterData(root, &reader, &read);
    if (!reader.ok()) {
      *error = reader.ErrorText();
      return false;
    }
    *data = std::move(read);
    return true;
  } catch (const std::exception& e) {
    *error = path + ": cannot read the aircraft data: " + e.what();
  }
  return false;
}

TrimProfile HelicopterTrimProfile() {
  TrimProfile p;
  p.pitch = 3.0 * kDegree;
  p.pitch_along_path = false;
  p.roll = -2.0 * kDegree;
  p.controls << 13.0 * kDegree, 0.0, 0.0, 6.0 * kDegree;
  p.hover = true;
  p.level_zero_sideslip = true;
  p.airplane_envelope = false;
  p.control_min << 0.0, -10.0 * kDegree, -8.0 * kDegree, -10.0 * kDegree;
  p.control_max << 20.0 * kDegree, 10.0 * kDegree, 8.0 * kDegree,
      20.0 * kDegree;
  return p;
}

}  // namespace ifd
