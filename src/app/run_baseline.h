// --problem=inverse --method=differentiation|integration: the marching
// baselines of src/baselines/ behind the command line, with the
// output files of the time elements (nodes.csv, elements.csv, summary.json
// with "method"). src/app/run_inverse.cc branches here for any --method other
// than time_elements.
#ifndef IFD_APP_RUN_BASELINE_H_
#define IFD_APP_RUN_BASELINE_H_

#include <string>

#include "ifd/app/run.h"

namespace ifd {

// "time_elements, differentiation, integration" for messages.
std::string InverseMethodNames();

// Same exit codes as Run: 0 success; 1 a march that stops (diverges,
// stalls) with where it stopped, no output written; 2 bad input (an unknown
// method, a maneuver the method cannot march, bad flags).
int RunBaselineInverse(const RunOptions& options);

}  // namespace ifd

#endif  // IFD_APP_RUN_BASELINE_H_
