#include "ifd/inverse/continuation.h"

#include <algorithm>
#include <cstdio>

#include "glog/logging.h"

namespace ifd {

bool SolveByContinuation(
    const AircraftModel& model, const ManeuverAtAmplitude& make, int n,
    const InverseOptions& options, const ContinuationOptions& continuation,
    InverseSolution* solution, std::unique_ptr<Maneuver>* maneuver,
    std::vector<ContinuationStep>* steps, std::string* error) {
  CHECK_GE(continuation.steps, 1);
  steps->clear();
  double amplitude = 0, increment = 1.0 / continuation.steps;
  int halvings = 0;
  bool solved_one = false;
  InverseSolution last;
  while (amplitude < 1.0) {
    const double next = std::min(1.0, amplitude + increment);
    std::unique_ptr<Maneuver> m = make(next, error);
    if (m == nullptr) return false;
    InverseSolution trial;
    if (!solved_one) {
      // The first step from its own trims.
      if (!SolveInverse(model, *m, n, options, &trial, error)) {
        *error = "amplitude continuation, step at amplitude " +
                 std::to_string(next) + ": " + *error;
        return false;
      }
    } else {
      // From the last solution; the translation gauge x_1 at this
      // maneuver's path.
      trial.tentative = last.tentative;
      trial.trajectory = last.trajectory;
      const std::optional<Eigen::Vector3d> x0 =
          m->reference().Position(trial.trajectory.t.front());
      if (x0) trial.trajectory.nodes[0].x = *x0;
      if (!SolvePeriodicFrom(model, *m, options, &trial, error)) return false;
    }
    steps->push_back({next, trial.converged, trial.iterations,
                      trial.final_residual_max_norm});
    if (options.print_iterations) {
      std::printf("amplitude continuation: a = %.4g %s in %d iterations\n",
                  next, trial.converged ? "converged" : "did not converge",
                  trial.iterations);
    }
    if (trial.converged) {
      amplitude = next;
      last = std::move(trial);
      solved_one = true;
      *maneuver = std::move(m);
      continue;
    }
    if (++halvings > continuation.max_halvings) {
      *error = "amplitude continuation: the step to amplitude " +
               std::to_string(next) + " did not converge after " +
               std::to_string(continuation.max_halvings) +
               " halvings of the increment (now " + std::to_string(increment) +
               ")";
      return false;
    }
    increment *= 0.5;
  }
  *solution = std::move(last);
  return true;
}

}  // namespace ifd
