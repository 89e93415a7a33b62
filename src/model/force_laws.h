// The explicit table of force laws (no self-registration). An aircraft file
// names its law with the `law:` key; the law reads its own top-level
// sections and makes the AircraftModel. Adding a law: a templated law header
// (the interface of src/model/linear_aero_law.h), its reader and one row in
// force_laws.cc; no solver changes.
#ifndef IFD_MODEL_FORCE_LAWS_H_
#define IFD_MODEL_FORCE_LAWS_H_

#include <memory>
#include <string>
#include <vector>

#include "ifd/io/yaml_reader.h"
#include "ifd/model/aircraft.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/helicopter_data.h"

namespace ifd {

struct ForceLawInfo {
  std::string name;  // the value of the aircraft file's law: key
  std::string summary;
  // The law's own top-level keys (besides AircraftBodyKeys()).
  std::vector<std::string> keys;
  // Reads the law's sections of `root` (the common keys are already in
  // `body`) and makes the model; on problems reports them to *reader and
  // returns nullptr.
  std::unique_ptr<AircraftModel> (*read)(const AircraftBodyData& body,
                                         const YamlEntries& root,
                                         YamlReader* reader);
};

const std::vector<ForceLawInfo>& ForceLaws();
const ForceLawInfo* FindForceLaw(const std::string& name);  // nullptr: none
std::string ForceLawNames();  // "linear_derivatives, ..." for messages

// Loads an aircraft file of any registered law. False with *error naming the
// file, line, key and problem (as LoadAircraft). Never aborts on bad input.
bool LoadAircraftModel(const std::string& path,
                       std::unique_ptr<AircraftModel>* model,
                       std::string* error);
// The same from YAML text; `source` names it in messages.
bool ParseAircraftModel(const std::string& yaml_text, const std::string& source,
                        std::unique_ptr<AircraftModel>* model,
                        std::string* error);

// Resolves the file's control_limits against the model's controls (keys
// ControlInfo::LimitKey) and sets them on the model [SI]; an unknown key is
// reported to *reader with its line.
void ApplyControlLimits(const std::vector<ControlLimitEntry>& limits,
                        YamlReader* reader, AircraftModel* model);

// The linear-derivatives model of `aircraft` (law: linear_derivatives);
// reference speed and length are its airspeed and mean chord.
std::unique_ptr<AircraftModel> MakeLinearAircraftModel(
    const AircraftData& aircraft);

// The quasi-steady helicopter model of `data` (law: helicopter_quasi_steady,
// src/model/helicopter_law.h): reference speed and length are its airspeed
// and rotor radius; the trim profile is the caller's (the aircraft file's
// reader sets HelicopterTrimProfile()). Compiled once here, so that a test
// or tool that edits the data does not instantiate the law's Jets itself.
std::unique_ptr<AircraftModel> MakeHelicopterModel(const HelicopterData& data);

}  // namespace ifd

#endif  // IFD_MODEL_FORCE_LAWS_H_
