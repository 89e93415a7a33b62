#include "ifd/app/run.h"

#include <string>

#include "ifd/app/run_common.h"
#include "ifd/core/name_table.h"

namespace ifd {
namespace {

// The problems of --problem, an explicit table.
struct ProblemInfo {
  const char* name;
  int (*run)(const RunOptions& options);
};

constexpr ProblemInfo kProblems[] = {
    {"inverse", &RunInverse},
    {"trim", &RunTrim},
    {"direct", &RunDirect},
};

}  // namespace

int Run(const RunOptions& options) {
  std::string error;
  if (!CheckNumericOptions(options, &error)) {
    return Fail(kExitBadInput, error);
  }
  // A sweep runs many inverse problems; --merge joins a sweep's shards.
  if (!options.sweep.empty() && !options.merge.empty()) {
    return Fail(kExitBadInput, "--sweep and --merge: give one of the two");
  }
  if (!options.sweep.empty()) return RunSweep(options);
  if (!options.merge.empty()) return RunMerge(options);
  if (const ProblemInfo* problem = FindByName(kProblems, options.problem)) {
    return problem->run(options);
  }
  return Fail(kExitBadInput, "--problem=" + options.problem +
                                 ": unknown problem (use " +
                                 NamesOf(kProblems) + ")");
}

}  // namespace ifd
