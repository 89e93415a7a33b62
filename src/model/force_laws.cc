#include "ifd/model/force_laws.h"

#include <utility>

#include "glog/logging.h"
#include "ifd/core/name_table.h"
#include "ifd/core/notation.h"
#include "ifd/core/text.h"
#include "ifd/model/aircraft_model_impl.h"
#include "ifd/model/helicopter_data.h"
#include "ifd/model/helicopter_law.h"
#include "ifd/model/linear_aero_law.h"

namespace ifd {
namespace {

std::unique_ptr<AircraftModel> ReadLinearModel(const AircraftBodyData& body,
                                               const YamlEntries& root,
                                               YamlReader* reader) {
  AircraftData aircraft;
  static_cast<AircraftBodyData&>(aircraft) = body;
  ReadLinearDerivatives(root, reader, &aircraft);
  if (!reader->ok()) return nullptr;
  return MakeLinearAircraftModel(aircraft);
}

// law: helicopter_quasi_steady. Reference speed: the file's
// flight_condition.airspeed_m_s; reference length: the rotor radius; the
// trims start and are checked as a helicopter's (HelicopterTrimProfile).
std::unique_ptr<AircraftModel> ReadHelicopterModel(const AircraftBodyData& body,
                                                   const YamlEntries& root,
                                                   YamlReader* reader) {
  HelicopterData data;
  static_cast<AircraftBodyData&>(data) = body;
  ReadHelicopterData(root, reader, &data);
  if (!reader->ok()) return nullptr;
  std::unique_ptr<AircraftModel> model = MakeHelicopterModel(data);
  // A helicopter's trim start, hover and control limits.
  model->set_trim_profile(HelicopterTrimProfile());
  return model;
}

}  // namespace

std::vector<ControlInfo> AirplaneControls() {
  return {{"aileron", "rad", "deg", kDegree},
          {"elevator", "rad", "deg", kDegree},
          {"rudder", "rad", "deg", kDegree},
          {"throttle", "-", "", 1.0}};
}

const std::vector<ForceLawInfo>& ForceLaws() {
  static const std::vector<ForceLawInfo> table = {
      {"linear_derivatives",
       "fixed wing, linear stability derivatives, constant thrust",
       LinearDerivativesKeys(), &ReadLinearModel},
      {"helicopter_quasi_steady",
       "helicopter: quasi-steady flapping rotor, Glauert inflow, tail rotor, "
       "fuselage and empennage",
       HelicopterKeys(), &ReadHelicopterModel},
  };
  return table;
}

const ForceLawInfo* FindForceLaw(const std::string& name) {
  return FindByName(ForceLaws(), name);
}

std::string ForceLawNames() { return NamesOf(ForceLaws()); }

bool ParseAircraftModel(const std::string& yaml_text, const std::string& source,
                        std::unique_ptr<AircraftModel>* model,
                        std::string* error) {
  CHECK(model != nullptr);
  CHECK(error != nullptr);
  YAML::Node document;
  if (!ParseYamlText(yaml_text, source, &document, error)) return false;
  try {
    YamlReader reader(source);
    // The law decides which top-level keys the file may have.
    const ForceLawInfo* law = nullptr;
    if (document.IsMap() && document["law"] && document["law"].IsScalar()) {
      law = FindForceLaw(document["law"].Scalar());
      if (law == nullptr) {
        reader.Fail(document["law"].Mark(), "law",
                    "unknown force law '" + document["law"].Scalar() +
                        "' (known: " + ForceLawNames() + ")");
        *error = reader.ErrorText();
        return false;
      }
    }
    std::vector<std::string> allowed = AircraftBodyKeys();
    if (law != nullptr) {
      allowed.insert(allowed.end(), law->keys.begin(), law->keys.end());
    }
    YamlEntries root;
    if (!reader.ReadMap(document, document.Mark(), "", allowed, &root)) {
      *error = reader.ErrorText();
      return false;
    }
    AircraftBodyData body;
    ReadAircraftBody(root, &reader, &body);
    std::unique_ptr<AircraftModel> made;
    if (law != nullptr) made = law->read(body, root, &reader);
    if (made != nullptr) {
      ApplyControlLimits(body.control_limits, &reader, made.get());
    }
    if (!reader.ok() || made == nullptr) {
      *error = reader.ErrorText();
      return false;
    }
    *model = std::move(made);
    return true;
  } catch (const std::exception& e) {
    *error = source + ": cannot read the aircraft data: " + e.what();
  }
  return false;
}

bool LoadAircraftModel(const std::string& path,
                       std::unique_ptr<AircraftModel>* model,
                       std::string* error) {
  std::string text;
  if (!ReadTextFile(path, "aircraft file", &text, error)) return false;
  return ParseAircraftModel(text, path, model, error);
}

void ApplyControlLimits(const std::vector<ControlLimitEntry>& limits,
                        YamlReader* reader, AircraftModel* model) {
  for (const ControlLimitEntry& entry : limits) {
    int found = -1;
    std::vector<std::string> keys;
    for (int k = 0; k < static_cast<int>(model->controls().size()); ++k) {
      const ControlInfo& control = model->controls()[k];
      keys.push_back(control.LimitKey());
      if (control.LimitKey() == entry.key) found = k;
    }
    const std::string known = Join(keys);
    if (found < 0) {
      reader->Fail(
          entry.mark, "control_limits." + entry.key,
          "unknown control of " + model->name() + " (known: " + known + ")");
      continue;
    }
    const double scale = model->controls()[found].display_scale;
    model->SetControlLimits(found, entry.lower * scale, entry.upper * scale);
  }
}

std::unique_ptr<AircraftModel> MakeHelicopterModel(const HelicopterData& data) {
  RigidBody rigid_body;
  rigid_body.mass = data.mass;
  rigid_body.inertia = data.inertia;
  rigid_body.gravity = kStandardGravity;
  return MakeAircraftModel(data.name, rigid_body,
                           HelicopterLaw(data, data.density), data.airspeed,
                           data.main_rotor.radius, HelicopterControls());
}

std::unique_ptr<AircraftModel> MakeLinearAircraftModel(
    const AircraftData& aircraft) {
  RigidBody body;
  body.mass = aircraft.mass;
  body.inertia = aircraft.inertia;
  body.gravity = kStandardGravity;
  return MakeAircraftModel(aircraft.name, body,
                           LinearAeroLaw::FromAircraft(aircraft),
                           aircraft.airspeed, aircraft.chord);
}

}  // namespace ifd
