// Amplitude continuation (docs/maneuvers.md): an aggressive maneuver solved
// as a sequence of maneuvers whose path departs from the steady flight by a
// growing fraction a of its departures, a_1 < a_2 < ... < 1, the first from
// its trims and each next one from the solution of the last (the same grid).
// A step that does not converge is retried at half the increment.
#ifndef IFD_INVERSE_CONTINUATION_H_
#define IFD_INVERSE_CONTINUATION_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"

namespace ifd {

// Makes the maneuver at amplitude a in (0, 1]; nullptr with *error.
using ManeuverAtAmplitude =
    std::function<std::unique_ptr<Maneuver>(double a, std::string* error)>;

struct ContinuationStep {
  double amplitude = 0;
  bool converged = false;
  int iterations = 0;
  double residual_max_norm = 0;
};

struct ContinuationOptions {
  int steps = 4;         // the first increment is 1 / steps
  int max_halvings = 4;  // of the increment, over the whole sequence
};

// Solves the maneuver at amplitude 1 by continuation on n elements. Returns
// false with *error on bad input, a failed trim of the first step, or when
// a step fails after max_halvings halvings (*steps lists every attempt).
// On success *solution is the converged solution at amplitude 1 (its
// tentative part that of the first step) and *maneuver the maneuver at 1.
bool SolveByContinuation(
    const AircraftModel& model, const ManeuverAtAmplitude& make, int n,
    const InverseOptions& options, const ContinuationOptions& continuation,
    InverseSolution* solution, std::unique_ptr<Maneuver>* maneuver,
    std::vector<ContinuationStep>* steps, std::string* error);

}  // namespace ifd

#endif  // IFD_INVERSE_CONTINUATION_H_
