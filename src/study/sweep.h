// Running the cases of a sweep (src/study/sweep_spec.h) in one process: one
// thread per case (InverseOptions::threads = 1), the chains of the sweep
// shared out among `jobs` workers, each case continued from its chain
// predecessor's solution when that start is closer than the trims.
#ifndef IFD_STUDY_SWEEP_H_
#define IFD_STUDY_SWEEP_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ifd/direct/validation.h"
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/report/report.h"
#include "ifd/study/sweep_spec.h"

namespace ifd {

// What every case shares.
struct SweepContext {
  const SweepSpec* spec = nullptr;
  std::string aircraft_path;  // for messages
  std::string aircraft_text;  // the aircraft file, patched per case
  std::string maneuver;       // a registered maneuver, or the file's name
  // A maneuver file (maneuver_path not empty): its text, patched per case,
  // and the folder its tables are read from.
  std::string maneuver_path;
  std::string maneuver_text;
  std::string maneuver_directory;
  double period = 0;      // fixed values (the maneuver's defaults filled in
  int elements = 0;       // when the spec gives none; a case that patches the
                          // file's period_s or elements takes the file's)
  InverseOptions solver;  // threads = 1, no iteration table
  bool validate = false;  // fly the controls (continuous 6-DOF)
  bool continuation = true;  // start from the chain predecessor
};

// A case's result: a row of cases.csv.
struct CaseResult {
  int index = 0;
  int chain = 0;
  std::vector<double> values;  // the effective value of every parameter
  bool converged = false;
  int iterations = 0;
  double final_residual = 0;
  // The Newton start: "trims", or "case <i>" (the chain predecessor's
  // solution shifted by the change of the trims, see ContinuationStart).
  std::string start;
  double start_residual = 0;  // scaled residual max-norm of the start
  ControlExtremes extremes;   // SI
  bool validated = false;
  double deviation_position = 0;  // continuous 6-DOF [m]
  double deviation_attitude = 0;  // [rad]
  double seconds = 0;
  std::string failure;  // empty: converged
};

// What a solved case leaves for its files (--keep_cases).
struct CaseArtifacts {
  const AircraftModel* model = nullptr;
  const Maneuver* maneuver = nullptr;
  const InverseSolution* solution = nullptr;
  const ValidationReport* validation = nullptr;  // nullptr: not validated
  int elements = 0;
  double period = 0;
};

// Called on the worker's thread after each case (artifacts nullptr when the
// case failed before a solution existed); must be thread-safe.
using CaseCallback =
    std::function<void(const CaseResult&, const CaseArtifacts*)>;

// The effective parameter values of a case (the fixed value or the
// aircraft or maneuver file's where the case sets none), in
// spec->parameters order.
std::vector<double> EffectiveValues(const SweepContext& context,
                                    const SweepCase& c);

// Runs `cases` (whole chains, in chain order within a chain) on `jobs`
// threads, calling `done` after each. Cases listed in `skip` (by index)
// are not run and start their chain's successors from the trims.
void RunSweepCases(const SweepContext& context,
                   const std::vector<SweepCase>& cases, int jobs,
                   const std::vector<bool>& skip, const CaseCallback& done);

// The continuation start: the trims of this case plus the predecessor's
// dynamic correction (its solution minus its trims; attitudes by the
// left rotation q_sol q_trim^*), on the same number of elements; element
// rates and angular momenta then recomputed from the attitudes ((d), (e)).
Trajectory ContinuationStart(const Trajectory& trims,
                             const Trajectory& previous_trims,
                             const Trajectory& previous_solution,
                             const Eigen::Matrix3d& inertia);

// Solves the periodic problem from the one of `starts` (trajectories on
// the grid of n = num_elements() elements over the maneuver's period) with
// the smallest scaled residual max-norm (*chosen its index, *start_residual
// that norm), as step 3 of SolveInverse; `tentative` is recorded in the
// solution. See the .cc for why this is not SolveInverse.
bool SolveInverseFrom(const AircraftModel& model, const Maneuver& maneuver,
                      const TentativeSolution& tentative,
                      const std::vector<const Trajectory*>& starts,
                      const InverseOptions& options, InverseSolution* solution,
                      int* chosen, double* start_residual, std::string* error);
// The same from one start.
bool SolveInverseFrom(const AircraftModel& model, const Maneuver& maneuver,
                      const TentativeSolution& tentative,
                      const Trajectory& start, const InverseOptions& options,
                      InverseSolution* solution, std::string* error);

}  // namespace ifd

#endif  // IFD_STUDY_SWEEP_H_
