// The files of a sweep folder:
//   cases.csv          one row per case (CasesColumns), written row by row as
//                      cases finish (a killed run leaves the finished ones, for
//                      --resume) and rewritten in case order at the end
//   sweep.json         the sweep's description (the sweep file's and the
//                      aircraft file's text, the solver settings, the shard),
//                      "complete": true once every case of the slice is done
//   feasibility.dat/.gp/.png   the feasibility map (FeasibilityFiles)
//   case_<index>/      with --keep_cases, each case's inverse-run files
#ifndef IFD_STUDY_SWEEP_OUTPUT_H_
#define IFD_STUDY_SWEEP_OUTPUT_H_

#include <map>
#include <string>
#include <vector>

#include "ifd/io/csv.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/report/report.h"
#include "ifd/study/sweep.h"
#include "ifd/study/sweep_spec.h"

namespace ifd {

// The reference limits of the aircraft's controls: those of the sweep file,
// and [0, 1] for a fraction control (the throttle) it does not name. False
// with *error if the file names a control the aircraft does not have.
bool ResolveLimits(const SweepSpec& spec,
                   const std::vector<ControlInfo>& controls,
                   std::vector<ControlLimit>* limits, std::string* error);

// The columns of cases.csv:
//   case, chain, <parameters>, converged (0/1), iterations, final_residual,
//   start ("trims" or "case <i>"), start_residual,
//   <control>_min, <control>_max   (display units: _deg for angles)
//   <control>_use                  for each control with a limit:
//                                  ControlUse of its extremes
//   peak_use, peak_control         the largest use and its control
//   deviation_m, deviation_deg     continuous 6-DOF flight (--validate)
//   seconds                        the case's wall time (the only timing
//                                  column)
//   failure                        empty, or why the case failed
// Undefined values (a failed case's controls) are empty fields.
std::vector<std::string> CasesColumns(const SweepSpec& spec,
                                      const std::vector<ControlInfo>& controls,
                                      const std::vector<ControlLimit>& limits);
std::vector<std::string> CasesCsvFields(
    const CaseResult& result, const std::vector<ControlInfo>& controls,
    const std::vector<ControlLimit>& limits);

// cases.csv read back: rows by case index, as text fields.
struct CasesTable {
  std::vector<std::string> columns;
  std::map<int, std::vector<std::string>> rows;
  int Column(const std::string& name) const;  // -1 if absent
};
// Parses cases.csv text. A last line without its newline (a run killed
// while writing it) is dropped; *dropped_partial says so. False with
// *error naming `source` and the line on a malformed file.
bool ParseCasesCsv(const std::string& text, const std::string& source,
                   CasesTable* table, bool* dropped_partial,
                   std::string* error);
std::string CasesCsvText(const CasesTable& table);  // rows in case order

// The map of the peak control use against the first one or two axes of the
// product (case order row-major, as MakeSweepCases): feasibility.dat and
// feasibility.gp (gnuplot draws feasibility.png from them). For two axes a
// colour map of peak_use with its contour at 1 and each control's own
// contour at use = 1, failed cases crossed; for one axis each control's use
// against the parameter with the region above 1 shaded. Empty (and *why
// set) when the sweep has no product or more than two axes.
std::map<std::string, std::string> FeasibilityFiles(const SweepSpec& spec,
                                                    const CasesTable& table,
                                                    std::string* why);

// The feasibility boundary in words, from the table: for each control with
// a limit the cases that exceed it, by axis values (for docs/sweeps.md and the
// console).
std::string DescribeFeasibility(const SweepSpec& spec, const CasesTable& table);

}  // namespace ifd

#endif  // IFD_STUDY_SWEEP_OUTPUT_H_
