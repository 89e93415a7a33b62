// The kinds of trim the command line offers (--problem=trim --maneuver=KIND),
// an explicit table like the maneuver registry: each kind turns the flags
// into a SteadyCondition or says which flag is wrong. Any registered
// maneuver is also a trim kind: its trim at --time.
#ifndef IFD_APP_TRIM_KINDS_H_
#define IFD_APP_TRIM_KINDS_H_

#include <memory>
#include <string>
#include <vector>

#include "ifd/app/run.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/trim/trim.h"

namespace ifd {

struct TrimRequest {
  const RunOptions* options = nullptr;
  const AircraftModel* model = nullptr;
  double speed = 0;  // [m/s], resolved from --speed or the aircraft
};

struct TrimKind {
  std::string name;
  std::string summary;
  // Fills *condition; false with *error naming the flag. May keep the
  // maneuver whose piloting condition the trim uses in *maneuver.
  bool (*make)(const TrimRequest& request, SteadyCondition* condition,
               std::unique_ptr<Maneuver>* maneuver, std::string* error);
};

const std::vector<TrimKind>& TrimKinds();
// The kind of `name`: a row of TrimKinds(), else the registered maneuver of
// that name (its trim at --time), else nullptr.
const TrimKind* FindTrimKind(const std::string& name);
std::string TrimKindNames();  // for messages and --help

}  // namespace ifd

#endif  // IFD_APP_TRIM_KINDS_H_
