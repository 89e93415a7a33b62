// --sweep=FILE: parse -> load -> solve (the cases, in parallel) -> report
// (--merge, the join of a sweep's shards, is src/app/run_merge.cc).
//
// A sweep folder is a journal rather than an all-or-nothing output folder:
// sweep.json is written first (its description, "complete": false),
// cases.csv grows by one complete row per finished case, so that a run
// that is stopped can be continued with --resume, and at the end cases.csv
// is rewritten in case order, the feasibility map drawn and sweep.json
// marked complete. Bad input is still found before anything is written.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>

#include "ifd/app/run_common.h"
#include "ifd/core/stopwatch.h"
#include "ifd/io/files.h"
#include "ifd/io/yaml_reader.h"
#include "ifd/maneuvers/files/maneuver_file.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/force_laws.h"
#include "ifd/report/report.h"
#include "ifd/study/key_path.h"
#include "ifd/study/sweep.h"
#include "ifd/study/sweep_folder.h"
#include "ifd/study/sweep_output.h"
#include "ifd/study/sweep_spec.h"

namespace ifd {
namespace {

namespace fs = std::filesystem;

// Everything a sweep needs, checked before any work.
struct SweepSetup {
  SweepSpec spec;
  SweepContext context;
  std::vector<ControlInfo> controls;
  std::vector<ControlLimit> limits;
  std::vector<std::string> columns;
  std::vector<SweepCase> cases;  // the slice
  int total_cases = 0;
  int shard_k = 0, shard_n = 1;
  int jobs = 1;
  Json description;
};

Json DescriptionJson(const SweepSetup& s, const RunOptions& o) {
  Json description = Json{
      {"sweep_text", s.spec.text},
      {"aircraft_text", s.context.aircraft_text},
      {"maneuver", s.context.maneuver},
      {"elements", s.context.elements},
      {"period_s", s.context.period},
      {"cases", s.total_cases},
      {"chains", NumChains(MakeSweepCases(s.spec))},
      {"tolerance", o.tolerance},
      {"max_iterations", o.max_iterations},
      {"trust_region", o.trust_region},
      {"linear_solver", o.linear_solver},
      {"sparse_library", o.sparse_library},
      {"sequencing_above", o.sequencing_above},
      {"validate", o.validate},
      {"continuation", o.continuation},
      {"columns", s.columns},
  };
  // Only where not the default, so that the folders of sweeps written
  // before the option stay resumable.
  if (o.coarsening != RunOptions().coarsening) {
    description["coarsening"] = o.coarsening;
  }
  // Only with a maneuver file, so that the folders of sweeps of registered
  // maneuvers written before maneuver files stay resumable.
  if (!s.context.maneuver_path.empty()) {
    description["maneuver_text"] = s.context.maneuver_text;
  }
  return description;
}

// "<sweep file>:<line>: <path>: " for a message about the sweep file.
std::string At(const std::string& sweep, int line, const std::string& path) {
  return sweep + (line > 0 ? ":" + std::to_string(line) : "") + ": " + path +
         ": ";
}

// The maneuver of the sweep: a maneuver file (context->maneuver_path and
// its text) or a registered maneuver; its default period and n.
bool ResolveManeuver(const RunOptions& options, const SweepSpec& spec,
                     SweepContext* c, double* default_period,
                     int* default_elements, std::string* error) {
  const SweepManeuver& m = spec.maneuver;
  std::string path = m.file;
  const bool plain = path.find_first_of("/\\.") == std::string::npos;
  if (!path.empty() && plain) {
    path = ShippedManeuverFile(m.file);
    if (path.empty()) {
      *error = At(options.sweep, m.line, "maneuver_file") + m.file +
               ": no shipped maneuver file of that name (data/maneuvers/" +
               m.file + ".yaml); give a path to a file";
      return false;
    }
  }
  if (path.empty()) {
    if (const ManeuverInfo* info = FindManeuver(m.name)) {
      c->maneuver = info->name;
      *default_period = info->default_period;
      *default_elements = info->default_elements;
      return true;
    }
    path = ShippedManeuverFile(m.name);
    if (path.empty()) {
      *error = At(options.sweep, m.line, "maneuver") + m.name +
               ": unknown maneuver (known: " + ManeuverNames() +
               ", or a file of data/maneuvers; or maneuver_file:)";
      return false;
    }
  }
  if (!ReadTextFile(path, "maneuver file", &c->maneuver_text, error)) {
    *error = At(options.sweep, m.line,
                m.file.empty() ? "maneuver" : "maneuver_file") +
             *error;
    return false;
  }
  const std::unique_ptr<ManeuverFile> file = ManeuverFile::Parse(
      c->maneuver_text, path, fs::path(path).parent_path().string(), error);
  if (file == nullptr) return false;
  c->maneuver_path = path;
  c->maneuver_directory = fs::path(path).parent_path().string();
  c->maneuver = file->name();
  *default_period = file->period();
  *default_elements = file->elements();
  return true;
}

// The flags a sweep takes and refuses: an output folder, no --period or
// --elements (the sweep file gives them).
bool CheckSweepFlags(const RunOptions& options, std::string* error) {
  if (options.output_dir.empty()) {
    *error = "--output_dir is required with --sweep";
    return false;
  }
  if (options.period != 0 || options.elements != 0) {
    *error = std::string(options.period != 0 ? "--period" : "--elements") +
             ": not used with --sweep (the sweep file gives period: and "
             "elements:)";
    return false;
  }
  return true;
}

// Every file key of the sweep: present and a plain number, before any
// solve; a maneuver.<key> needs a maneuver file.
bool CheckFileKeys(const RunOptions& options, const SweepSpec& spec,
                   const SweepContext& c, std::string* error) {
  for (const SweepParameter& p : spec.parameters) {
    double value = 0;
    if (p.kind == SweepParameterKind::kAircraftKey &&
        !ReadYamlNumber(c.aircraft_text, p.key, &value, error)) {
      *error = At(options.sweep, p.line, p.path) + *error + " (" +
               c.aircraft_path + ")";
      return false;
    }
    if (p.kind != SweepParameterKind::kManeuverKey) continue;
    if (c.maneuver_path.empty()) {
      const bool form = !ShippedManeuverFile(c.maneuver).empty();
      *error = At(options.sweep, p.line, p.path) + "the maneuver " +
               c.maneuver +
               " is a registered (C++) maneuver, not a file; a "
               "maneuver.<key> needs a maneuver file (" +
               (form ? "maneuver_file: " + c.maneuver + " is its file form"
                     : "maneuver_file:") +
               ")";
      return false;
    }
    if (!ReadYamlNumber(c.maneuver_text, p.key, &value, error,
                        "maneuver file")) {
      *error = At(options.sweep, p.line, p.path) + *error + " (" +
               c.maneuver_path + ")";
      return false;
    }
  }
  return true;
}

// The solver settings of every case: one thread per case (the cases run
// in parallel), no iteration table.
bool SweepSolverOptions(const RunOptions& options, InverseOptions* solver,
                        std::string* error) {
  solver->tolerance = options.tolerance;
  solver->max_iterations = options.max_iterations;
  solver->threads = 1;  // one thread per case, cases in parallel
  solver->sequencing_above = options.sequencing_above;
  solver->coarsening = options.coarsening;
  solver->print_iterations = false;
  return ParseTrustRegion(options.trust_region, &solver->trust_region, error) &&
         ParseLinearSolver(options.linear_solver, &solver->linear_solver,
                           error) &&
         ParseSparseLibrary(options.sparse_library, &solver->sparse_library,
                            error);
}

// The sweep's aircraft file, read and loaded (the controls and their
// limits, the columns of cases.csv).
bool LoadSweepAircraft(const RunOptions& options, SweepSetup* s,
                       std::string* error) {
  SweepContext& c = s->context;
  c.aircraft_path =
      s->spec.aircraft.empty() ? options.aircraft : s->spec.aircraft;
  if (!ReadTextFile(c.aircraft_path, "aircraft file", &c.aircraft_text,
                    error)) {
    return false;
  }
  std::unique_ptr<AircraftModel> model;
  if (!ParseAircraftModel(c.aircraft_text, c.aircraft_path, &model, error) ||
      !CheckFileKeys(options, s->spec, c, error)) {
    return false;
  }
  s->controls = model->controls();
  if (!ResolveLimits(s->spec, s->controls, &s->limits, error)) return false;
  s->columns = CasesColumns(s->spec, s->controls, s->limits);
  return true;
}

bool ParseSweepSetup(const RunOptions& options, SweepSetup* s,
                     std::string* error) {
  if (!CheckSweepFlags(options, error) ||
      !ReadSweepFile(options.sweep, &s->spec, error)) {
    return false;
  }
  if (!options.shard.empty() &&
      !ParseShard(options.shard, &s->shard_k, &s->shard_n, error)) {
    return false;
  }
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  s->jobs = options.jobs > 0 ? options.jobs : std::max(1, cores);
  SweepContext& c = s->context;
  c.spec = &s->spec;
  double default_period = 0;
  int default_elements = 0;
  if (!ResolveManeuver(options, s->spec, &c, &default_period, &default_elements,
                       error)) {
    return false;
  }
  c.period = s->spec.period > 0 ? s->spec.period : default_period;
  c.elements = s->spec.elements > 0 ? s->spec.elements : default_elements;
  if (!LoadSweepAircraft(options, s, error) ||
      !SweepSolverOptions(options, &c.solver, error)) {
    return false;
  }
  c.validate = options.validate;
  c.continuation = options.continuation;
  const std::vector<SweepCase> all = MakeSweepCases(s->spec);
  s->total_cases = static_cast<int>(all.size());
  for (const SweepCase& sc : all) {
    if (InShard(sc, s->shard_k, s->shard_n)) s->cases.push_back(sc);
  }
  s->description = DescriptionJson(*s, options);
  return true;
}

Json ShardJson(const SweepSetup& s) {
  return Json{{"k", s.shard_k}, {"n", s.shard_n}};
}

// The progress line on stderr: overwritten in place on a terminal, a line
// every 10 s otherwise.
class Progress {
 public:
  Progress(int total, int already) : total_(total), done_(already) {
    tty_ = ::isatty(STDERR_FILENO) == 1;
  }
  void CaseDone(bool failed) {
    ++done_;
    ++run_;
    if (failed) ++failed_;
    const double now = SecondsSince(start_);
    if (now - last_ < (tty_ ? 0.2 : 10.0) && done_ < total_) return;
    last_ = now;
    Print(now, done_ == total_);
  }
  void Finish() {
    if (tty_ && run_ > 0) std::fputc('\n', stderr);
  }

 private:
  void Print(double now, bool last) {
    const double rate = run_ / std::max(now, 1e-9);
    const double left = (total_ - done_) / std::max(rate, 1e-9);
    std::fprintf(stderr,
                 "%ssweep: %d/%d cases done, %d failed, %.1f cases/s, "
                 "%.0f s left%s",
                 tty_ ? "\r" : "", done_, total_, failed_, rate, left,
                 tty_ ? "   " : "\n");
    (void)last;
    std::fflush(stderr);
  }
  const TimePoint start_ = Now();
  int total_, done_, run_ = 0, failed_ = 0;
  double last_ = -1e9;
  bool tty_ = false;
};

// --resume: the folder holds this sweep's slice (its sweep.json's shard
// and description); *done the complete rows of its cases.csv, which is
// rewritten without a partial last row.
bool ResumeSweepFolder(const RunOptions& options, const SweepSetup& s,
                       CasesTable* done, std::string* error) {
  const fs::path dir(options.output_dir);
  const std::string flag = "--output_dir=" + options.output_dir;
  Json previous;
  if (!ReadSweepJson((dir / "sweep.json").string(), &previous, error)) {
    *error = flag + ": --resume: " + *error;
    return false;
  }
  if (previous["shard"] != ShardJson(s)) {
    *error = flag + ": --resume: the folder holds shard " +
             previous["shard"].dump() + ", not " + ShardJson(s).dump();
    return false;
  }
  for (const auto& [key, value] : s.description.items()) {
    if (previous["description"][key] != value) {
      *error = flag + ": --resume: the folder holds another sweep (its " + key +
               " differs); give a new folder";
      return false;
    }
  }
  std::string text;
  bool partial = false;
  const std::string cases_path = (dir / "cases.csv").string();
  if (ReadTextFile(cases_path, "cases file", &text, error)) {
    if (!ParseCasesCsv(text, cases_path, done, &partial, error)) {
      return false;
    }
    if (done->columns != s.columns) {
      *error = cases_path + ": other columns than this sweep's";
      return false;
    }
  }
  // Only complete rows stay (a partial last row is dropped).
  return WriteFiles(dir.string(), {{"cases.csv", CasesCsvText(*done)}}, error);
}

// --overwrite: the folder is emptied, only if it is a sweep's (it holds a
// sweep.json and nothing a sweep does not write).
bool ClearSweepFolder(const RunOptions& options, std::string* error) {
  const fs::path dir(options.output_dir);
  const std::string flag = "--output_dir=" + options.output_dir;
  std::error_code ec;
  if (!options.overwrite) {
    *error = flag +
             ": the folder is not empty; give a new folder, --resume to "
             "continue this sweep, or --overwrite to replace it";
    return false;
  }
  if (!fs::exists(dir / "sweep.json", ec)) {
    *error = flag +
             ": --overwrite: the folder holds no sweep.json, so it "
             "is not a sweep's folder; it is left as it is";
    return false;
  }
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!IsSweepOutputName(name)) {
      *error = flag + ": --overwrite: the folder holds " + name +
               ", which a sweep does not write; it is left as it is";
      return false;
    }
  }
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    fs::remove_all(entry.path(), ec);
  }
  return true;
}

// The output folder of a fresh run or a resumed one: *done the cases
// already in its cases.csv.
bool OpenSweepFolder(const RunOptions& options, const SweepSetup& s,
                     CasesTable* done, std::string* error) {
  const fs::path dir(options.output_dir);
  std::error_code ec;
  const bool exists = fs::exists(dir, ec);
  if (exists && !fs::is_directory(dir, ec)) {
    *error = "--output_dir=" + options.output_dir + ": not a folder";
    return false;
  }
  const bool empty = !exists || fs::is_empty(dir, ec);
  done->columns = s.columns;
  if (!empty && options.resume) {
    return ResumeSweepFolder(options, s, done, error);
  }
  if (!empty && !ClearSweepFolder(options, error)) return false;
  Json sweep = {{"ifd_sweep", 1},
                {"complete", false},
                {"shard", ShardJson(s)},
                {"sweep_file", options.sweep},
                {"aircraft_file", s.context.aircraft_path},
                {"maneuver_file", s.context.maneuver_path},
                {"description", s.description}};
  return WriteFiles(dir.string(),
                    {{"sweep.json", sweep.dump(2) + "\n"},
                     {"cases.csv", JoinCsvLine(s.columns) + "\n"}},
                    error);
}

// The summary of the sweep and its feasibility boundary on stdout.
void PrintSummary(const std::string& dir, const Json& summary,
                  const Json& map) {
  std::printf(
      "sweep: %d cases, %d converged, %d failed, %d beyond a reference "
      "limit; %d Newton iterations (%d cases continued from a neighbour, "
      "%d iterations)\n",
      summary["cases"].get<int>(), summary["converged"].get<int>(),
      summary["failed"].get<int>(), summary["beyond_a_limit"].get<int>(),
      summary["newton_iterations"].get<int>(),
      summary["continued_cases"].get<int>(),
      summary["continued_iterations"].get<int>());
  std::printf("sweep: ran %d cases in %.2f s (%.2f cases/s)\n",
              summary["cases_run_now"].get<int>(),
              summary["seconds_now"].get<double>(),
              summary["cases_per_second_now"].get<double>());
  if (map.contains("boundary")) {
    std::printf("%s", map["boundary"].get<std::string>().c_str());
  }
  std::printf("wrote %s/cases.csv, sweep.json%s\n", dir.c_str(),
              map["png"].is_string() ? ", feasibility.png" : "");
}

// --keep_cases: a solved case's inverse-run files in case_<index>/ (a
// failure to write them is a warning).
void WriteCaseFolder(const RunOptions& case_options, const SweepSetup& setup,
                     const CaseResult& result, const CaseArtifacts& artifacts) {
  RunOptions o = case_options;
  o.period = artifacts.period;
  o.elements = artifacts.elements;
  o.aircraft = setup.context.aircraft_path;
  o.maneuver_file = setup.context.maneuver_path;
  o.output_dir = (fs::path(case_options.output_dir) /
                  ("case_" + std::to_string(result.index)))
                     .string();
  InverseReport report;
  report.options = &o;
  report.model = artifacts.model;
  report.maneuver = artifacts.maneuver;
  report.elements = artifacts.elements;
  report.period = artifacts.period;
  report.solution = artifacts.solution;
  report.validation = artifacts.validation;
  report.extremes = result.extremes;
  OutputFolder folder;
  Json summary = InverseSummaryJson(report, result.seconds);
  std::string case_error;
  if (!folder.Open(o.output_dir, /*overwrite=*/true, {}, &case_error) ||
      !WriteOutput(&folder, InverseFiles(report, summary), false,
                   &case_error)) {
    Warn("case " + std::to_string(result.index) + ": " + case_error);
  }
}

// Solves the cases of the slice not in *table yet, each row appended to
// cases.csv and added to *table as it finishes; *run the cases run.
int SolveSweepCases(const RunOptions& options, const SweepSetup& setup,
                    CasesTable* table, int* run) {
  std::vector<bool> skip(setup.total_cases, false);
  for (const auto& [index, fields] : table->rows) {
    if (index < setup.total_cases) skip[index] = true;
  }
  const int already = static_cast<int>(table->rows.size());
  const std::string cases_path =
      (fs::path(options.output_dir) / "cases.csv").string();
  FILE* cases_file = std::fopen(cases_path.c_str(), "a");
  if (cases_file == nullptr) {
    return Fail(kExitFailure, cases_path + ": cannot open for appending");
  }
  std::mutex mutex;
  Progress progress(static_cast<int>(setup.cases.size()), already);
  bool write_failed = false;
  RunOptions case_options = options;
  case_options.quiet = true;
  case_options.plots = false;
  auto done = [&](const CaseResult& result, const CaseArtifacts* artifacts) {
    const std::vector<std::string> fields =
        CasesCsvFields(result, setup.controls, setup.limits);
    const std::string row = JoinCsvLine(fields);
    if (options.keep_cases && artifacts != nullptr) {
      WriteCaseFolder(case_options, setup, result, *artifacts);
    }
    std::lock_guard<std::mutex> lock(mutex);
    ++*run;
    if (std::fputs((row + "\n").c_str(), cases_file) < 0 ||
        std::fflush(cases_file) != 0) {
      write_failed = true;
    }
    table->rows.emplace(result.index, fields);
    progress.CaseDone(!result.failure.empty());
  };
  RunSweepCases(setup.context, setup.cases, setup.jobs, skip, done);
  progress.Finish();
  if (std::fclose(cases_file) != 0 || write_failed) {
    return Fail(kExitFailure, cases_path + ": cannot write the rows");
  }
  return kExitOk;
}

// The report: cases.csv in case order, the map, sweep.json complete, and
// the summary on stdout.
int ReportSweep(const RunOptions& options, const SweepSetup& setup,
                const CasesTable& table, double seconds, int run) {
  const std::string& dir = options.output_dir;
  std::string error, plot_warning;
  Json map = Json::object();
  if (!WriteFiles(dir, {{"cases.csv", CasesCsvText(table)}}, &error) ||
      !WriteFeasibility(dir, setup.spec, table, options.plots, &map,
                        &plot_warning, &error)) {
    return Fail(kExitFailure, error);
  }
  if (!plot_warning.empty()) Warn(plot_warning);
  const Json summary = SweepSummaryJson(table, seconds, run);
  Json sweep = {{"ifd_sweep", 1},
                {"complete", true},
                {"shard", ShardJson(setup)},
                {"sweep_file", options.sweep},
                {"aircraft_file", setup.context.aircraft_path},
                {"maneuver_file", setup.context.maneuver_path},
                {"jobs", setup.jobs},
                {"summary", summary},
                {"map", map},
                {"description", setup.description}};
  if (!WriteFiles(dir, {{"sweep.json", sweep.dump(2) + "\n"}}, &error)) {
    return Fail(kExitFailure, error);
  }
  if (!options.quiet) PrintSummary(dir, summary, map);
  // A whole sweep of which no case converged has no answer: a failure,
  // with the first case's reason (all are in cases.csv, column failure).
  // (A shard's cases are part of one: its exit says only that it ran.)
  const int cases = summary["cases"].get<int>();
  if (setup.shard_n == 1 && cases > 0 && summary["converged"].get<int>() == 0) {
    const int c_failure = table.Column("failure");
    std::string first;
    if (c_failure >= 0 && !table.rows.empty()) {
      first = table.rows.begin()->second[c_failure];
    }
    return Fail(
        kExitFailure,
        "sweep: none of the " + std::to_string(cases) + " cases converged" +
            (first.empty() ? std::string() : " (case 1: " + first + ")") +
            "; every case's reason is in " + dir +
            "/cases.csv, column failure");
  }
  return kExitOk;
}

}  // namespace

int RunSweep(const RunOptions& options) {
  const auto start = Now();
  std::string error;
  SweepSetup setup;
  CasesTable table;
  if (!ParseSweepSetup(options, &setup, &error) ||
      !OpenSweepFolder(options, setup, &table, &error)) {
    return Fail(kExitBadInput, error);
  }
  int run = 0;
  const int solved = SolveSweepCases(options, setup, &table, &run);
  if (solved != kExitOk) return solved;
  return ReportSweep(options, setup, table, SecondsSince(start), run);
}

}  // namespace ifd
