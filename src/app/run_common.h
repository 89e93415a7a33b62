// What the problem runners of src/run_*.cc share: exit codes, the error
// line, the aircraft loading step and the names of the Ceres options.
#ifndef IFD_APP_RUN_COMMON_H_
#define IFD_APP_RUN_COMMON_H_

#include <memory>
#include <string>

#include "ceres/types.h"
#include "ifd/app/run.h"
#include "ifd/core/stopwatch.h"
#include "ifd/core/text.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/periodic/problem_checks.h"

namespace ifd {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;   // a solve that fails or does not converge
constexpr int kExitBadInput = 2;  // flags, files, impossible problems

// Prints "ifd: error: <message>" to stderr and returns `code`.
int Fail(int code, const std::string& message);
// Prints "ifd: warning: <message>" to stderr.
void Warn(const std::string& message);

// Step "check" of every problem, before any work: every number of
// `options` is finite and inside its range of src/core/input_limits.h (also the
// flags the problem does not use, so that a typo never passes silently);
// false with *error naming the flag, its value and the range.
bool CheckNumericOptions(const RunOptions& options, std::string* error);

// Step "load": the aircraft file of --aircraft with its force law.
bool LoadModel(const RunOptions& options, std::unique_ptr<AircraftModel>* model,
               std::string* error);

// The Ceres option names of the command line, through Ceres's own parsers
// (case-insensitive): false with *error naming the flag and the choices.
bool ParseTrustRegion(const std::string& name,
                      ceres::TrustRegionStrategyType* type, std::string* error);
bool ParseLinearSolver(const std::string& name, ceres::LinearSolverType* type,
                       std::string* error);
bool ParseSparseLibrary(const std::string& name,
                        ceres::SparseLinearAlgebraLibraryType* type,
                        std::string* error);

// The problems (--problem) and their runners, an explicit table.
int RunInverse(const RunOptions& options);
int RunTrim(const RunOptions& options);
int RunDirect(const RunOptions& options);
// --sweep and --merge (src/app/run_sweep.cc).
int RunSweep(const RunOptions& options);
int RunMerge(const RunOptions& options);

}  // namespace ifd

#endif  // IFD_APP_RUN_COMMON_H_
