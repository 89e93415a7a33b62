// --problem=trim: parse -> load -> solve -> check -> report.
#include <cmath>
#include <memory>

#include "ifd/app/run_common.h"
#include "ifd/app/trim_kinds.h"
#include "ifd/report/report.h"
#include "ifd/trim/trim.h"

namespace ifd {

int RunTrim(const RunOptions& options) {
  // Parse.
  const std::string& name =
      options.maneuver.empty() ? "level" : options.maneuver;
  const TrimKind* kind = FindTrimKind(name);
  if (kind == nullptr) {
    return Fail(kExitBadInput, "--maneuver=" + name + ": unknown trim (use " +
                                   TrimKindNames() + ")");
  }
  if (!(options.speed >= 0) || !std::isfinite(options.speed)) {
    return Fail(kExitBadInput,
                "--speed=" + FormatNumber(options.speed) +
                    ": must be a positive speed in m/s (0: the aircraft's)");
  }
  // Load.
  std::unique_ptr<AircraftModel> model;
  std::string error;
  if (!LoadModel(options, &model, &error)) return Fail(kExitBadInput, error);
  TrimRequest request;
  request.options = &options;
  request.model = model.get();
  request.speed = options.speed > 0 ? options.speed : model->reference_speed();
  SteadyCondition condition;
  std::unique_ptr<Maneuver> maneuver;  // keeps the piloting condition alive
  if (!kind->make(request, &condition, &maneuver, &error)) {
    return Fail(kExitBadInput, error);
  }
  // Solve.
  TrimResult trim;
  DefaultTrimGuess(*model, condition, &trim.q, &trim.delta);
  TrimOptions trim_options;
  trim_options.tolerance = options.tolerance;
  trim_options.max_iterations = options.max_iterations;
  if (!SolveTrim(*model, condition, trim_options, &trim, &error)) {
    return Fail(kExitFailure, error);
  }
  // Check.
  if (!CheckTrimRange(*model, condition, trim, &error)) {
    return Fail(kExitFailure, error);
  }
  // Report.
  PrintTrim(*model, condition, trim);
  return kExitOk;
}

}  // namespace ifd
