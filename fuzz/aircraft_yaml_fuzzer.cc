// libFuzzer target: the aircraft YAML loader (ParseAircraftModel, every
// registered force law) on arbitrary text. It must never crash, abort,
// throw or report without bounds; a model it accepts must have the
// reference scales the residual factories CHECK.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "ifd/core/input_limits.h"
#include "ifd/model/force_laws.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::unique_ptr<ifd::AircraftModel> model;
  std::string error;
  if (ifd::ParseAircraftModel(text, "fuzz.yaml", &model, &error)) {
    const ifd::Scales& s = model->scales();
    if (!(model->reference_speed() >= ifd::limits::kMinSpeed &&
          model->reference_speed() <= ifd::limits::kMaxSpeed) ||
        !(s.linear_momentum > 0) || !(s.angular_momentum > 0) ||
        !(s.force > 0) || !(s.moment > 0) || !std::isfinite(s.moment)) {
      __builtin_trap();  // accepted a model the solvers cannot use
    }
  } else if (error.empty() || error.size() > 64 * 1024) {
    __builtin_trap();  // a failure without a message, or an unbounded one
  }
  return 0;
}
