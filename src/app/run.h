// Run(options): everything the command-line tool does, as a testable
// library function. tools/ifd_main.cc only maps gflags onto RunOptions.
#ifndef IFD_APP_RUN_H_
#define IFD_APP_RUN_H_

#include <string>

#include "ifd/report/run_options.h"

namespace ifd {

// Returns the process exit code: 0 on success; 1 on a solve that fails or
// does not converge; 2 on bad input. Messages go to stderr, results to
// stdout and the output files. No output file is written unless the whole
// run succeeded.
int Run(const RunOptions& options);

}  // namespace ifd

#endif  // IFD_APP_RUN_H_
