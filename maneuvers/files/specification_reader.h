// The specification keys of a maneuver file (docs/maneuvers.md, "Limits and
// the soft form"; docs/method.md section 10): `limits` (all, none, or a
// list of control names), `form` (nominal | soft), `regularization`
// (<control limit key>: reference in display units) and
// `regularization_rate` (<control limit key>_s: reference rate in display
// units per second).
#ifndef IFD_MANEUVERS_FILES_SPECIFICATION_READER_H_
#define IFD_MANEUVERS_FILES_SPECIFICATION_READER_H_

#include "ifd/io/yaml_reader.h"
#include "ifd/maneuvers/constraints/specification.h"
#include "ifd/model/aircraft_model.h"
#include "yaml-cpp/yaml.h"

namespace ifd {

// Reads them from the document's top-level entries into *spec (its
// references are the constraints' business); *regularized counts the
// controls with a regularization or a rate regularization.
void ReadSpecification(const AircraftModel& aircraft, const YamlEntries& top,
                       const YAML::Mark& top_mark, YamlReader* reader,
                       Specification* spec, int* regularized);

}  // namespace ifd

#endif  // IFD_MANEUVERS_FILES_SPECIFICATION_READER_H_
