// What the sweep runner and the merge of shards share about a sweep folder
// (src/study/sweep_output.h lists its files): the names a sweep writes,
// sweep.json read back, the feasibility map written into the folder, and
// the summary of sweep.json.
#ifndef IFD_STUDY_SWEEP_FOLDER_H_
#define IFD_STUDY_SWEEP_FOLDER_H_

#include <string>

#include "ifd/report/report.h"
#include "ifd/study/sweep_output.h"
#include "ifd/study/sweep_spec.h"

namespace ifd {

// The names a sweep writes into its folder: cases.csv, sweep.json,
// feasibility*, case_*.
bool IsSweepOutputName(const std::string& name);

// A sweep.json (`path`) read back: an object with a description and the
// complete flag; false with *error naming the file otherwise.
bool ReadSweepJson(const std::string& path, Json* json, std::string* error);

// The feasibility files and (with `plots`) their plot, into `dir`, and
// sweep.json's "map" entry into *map. A gnuplot failure is no error: its
// message goes to *plot_warning (empty when there is none).
bool WriteFeasibility(const std::string& dir, const SweepSpec& spec,
                      const CasesTable& table, bool plots, Json* map,
                      std::string* plot_warning, std::string* error);

// sweep.json's "summary" of the cases in `table`: converged, failed,
// beyond a limit, Newton iterations, continued cases; `run` cases run now
// in `seconds`.
Json SweepSummaryJson(const CasesTable& table, double seconds, int run);

}  // namespace ifd

#endif  // IFD_STUDY_SWEEP_FOLDER_H_
