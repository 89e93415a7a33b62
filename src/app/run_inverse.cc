// --problem=inverse: parse -> load -> solve -> validate -> report.
#include <array>
#include <cmath>
#include <memory>
#include <sstream>

#include "ifd/app/compare.h"
#include "ifd/app/run_baseline.h"
#include "ifd/app/run_common.h"
#include "ifd/core/input_limits.h"
#include "ifd/core/name_table.h"
#include "ifd/core/stopwatch.h"
#include "ifd/direct/validation.h"
#include "ifd/inverse/continuation.h"
#include "ifd/inverse/inverse.h"
#include "ifd/inverse/periodic_solvers.h"
#include "ifd/maneuvers/files/flight_record.h"
#include "ifd/maneuvers/files/maneuver_file.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/report/report.h"
#include "ifd/solvers/newton_lu.h"

namespace ifd {
namespace {

// What the flags ask for, checked before any work.
struct InverseSetup {
  const ManeuverInfo* maneuver = nullptr;  // a C++ maneuver, or
  std::unique_ptr<ManeuverFile> file;      // one read from a file, or
  std::unique_ptr<FlightRecord> record;    // a recorded trajectory
  double period = 0;
  int elements = 0;
  InverseOptions solver;
};

bool ParseGridAndSolver(const RunOptions& options, const std::string& grid,
                        InverseSetup* setup, std::string* error);

// --trajectory: the record read and checked, its span the period; n from
// --elements, else the record's intervals (odd, at most 1001).
bool ParseRecord(const RunOptions& options, InverseSetup* setup,
                 std::string* error) {
  if (!options.maneuver_file.empty() || !options.maneuver.empty()) {
    *error =
        "--trajectory: the record is the maneuver; give no "
        "--maneuver or --maneuver_file with it";
    return false;
  }
  if (options.period != 0) {
    *error =
        "--period: a recorded trajectory's period is its span (t of "
        "the last row - t of the first); give no --period with "
        "--trajectory";
    return false;
  }
  setup->record = std::make_unique<FlightRecord>();
  if (!ReadFlightRecord(options.trajectory, setup->record.get(), error)) {
    return false;
  }
  const FlightRecord& record = *setup->record;
  const std::string closure = RecordClosureWarning(record);
  if (!closure.empty()) Warn(closure);
  setup->period = record.period();
  int n = options.elements;
  if (n == 0) {
    n = std::min(record.rows() - 1, 1001);
    if (n % 2 == 0) --n;
  }
  setup->elements = n;
  return ParseGridAndSolver(options,
                            "--elements=" + std::to_string(n) +
                                ", --trajectory=" + options.trajectory +
                                " (T = " + FormatNumber(setup->period) + " s)",
                            setup, error) &&
         CheckRecordForGrid(record, n, error);
}

bool ParseInverse(const RunOptions& options, InverseSetup* setup,
                  std::string* error) {
  if (options.output_dir.empty()) {
    *error = "--output_dir is required";
    return false;
  }
  if (!options.trajectory.empty()) return ParseRecord(options, setup, error);
  // --maneuver_file, else a C++ maneuver, else data/maneuvers/NAME.yaml.
  std::string file = options.maneuver_file;
  if (file.empty()) setup->maneuver = FindManeuver(options.maneuver);
  if (file.empty() && setup->maneuver == nullptr) {
    file = ShippedManeuverFile(options.maneuver);
  }
  if (!file.empty()) {
    setup->file = ManeuverFile::Load(file, error);
    if (setup->file == nullptr) return false;
  } else if (setup->maneuver == nullptr) {
    *error = "--maneuver=" + options.maneuver +
             ": unknown maneuver (known: " + ManeuverNames() +
             ", or a file of data/maneuvers; or --maneuver_file)";
    return false;
  }
  if (options.period < 0 || !std::isfinite(options.period)) {
    *error = "--period=" + FormatNumber(options.period) +
             ": the period must be a positive number of seconds";
    return false;
  }
  setup->period = options.period > 0 ? options.period
                  : setup->file      ? setup->file->period()
                                     : setup->maneuver->default_period;
  setup->elements = options.elements != 0 ? options.elements
                    : setup->file         ? setup->file->elements()
                                          : setup->maneuver->default_elements;
  return ParseGridAndSolver(options,
                            "--elements=" + std::to_string(setup->elements) +
                                ", --period=" + FormatNumber(setup->period),
                            setup, error);
}

// The checks of the grid (n odd and >= 3, T > 0, the element length in
// range; `grid` names where they came from) and of the solver options, any
// maneuver.
bool ParseGridAndSolver(const RunOptions& options, const std::string& grid,
                        InverseSetup* setup, std::string* error) {
  if (!CheckPeriodicGrid(setup->elements, setup->period, error,
                         setup->file == nullptr || setup->file->periodic())) {
    *error = grid + ": " + *error;
    return false;
  }
  const double dt = setup->period / setup->elements;
  if (!(dt >= limits::kMinStep && dt <= limits::kMaxStep)) {
    *error = grid + ": the element length " + FormatNumber(dt) +
             " s is outside [" + FormatNumber(limits::kMinStep) + ", " +
             FormatNumber(limits::kMaxStep) + "] s";
    return false;
  }
  if (!CheckProblemSize(setup->elements, error)) return false;
  if (!(options.tolerance > 0)) {
    *error = "--tolerance must be positive";
    return false;
  }
  if (options.threads < 0) {
    *error = "--threads must be 0 (automatic) or more";
    return false;
  }
  InverseOptions& s = setup->solver;
  s.tolerance = options.tolerance;
  s.max_iterations = options.max_iterations;
  s.threads = options.threads;
  s.sequencing_above = options.sequencing_above;
  s.coarsening = options.coarsening;
  s.print_iterations = !options.quiet;
  s.solver = options.solver;
  return ParseTrustRegion(options.trust_region, &s.trust_region, error) &&
         ParseLinearSolver(options.linear_solver, &s.linear_solver, error) &&
         ParseSparseLibrary(options.sparse_library, &s.sparse_library, error) &&
         FindPeriodicSolver(options.solver, error) != nullptr &&
         ParseSparseLu(options.sparse_lu, &s.sparse_lu, error);
}

// --limits and --form over the maneuver's specification (docs/running.md
// section 4, docs/method.md section 10).
bool ApplySpecificationFlags(const RunOptions& options,
                             const AircraftModel& model, Specification* spec,
                             std::string* error) {
  const std::vector<ControlInfo>& controls = model.controls();
  const std::string names = NamesOf(controls);
  if (options.limits == "all" || options.limits == "none") {
    spec->limits.fill(options.limits == "all");
  } else if (!options.limits.empty()) {
    spec->limits.fill(false);
    std::stringstream list(options.limits);
    std::string name;
    while (std::getline(list, name, ',')) {
      int found = -1;
      for (int k = 0; k < kNumControls; ++k) {
        if (controls[k].name == name) found = k;
      }
      if (found < 0) {
        *error = "--limits=" + options.limits + ": unknown control '" + name +
                 "' of " + model.name() +
                 " (all, none, or a comma list of: " + names + ")";
        return false;
      }
      spec->limits[found] = true;
    }
  }
  for (int k = 0; k < kNumControls; ++k) {
    if (spec->limits[k] && !controls[k].limited()) {
      *error = "limits on " + controls[k].name + ": the aircraft file of " +
               model.name() + " gives no control_limits for it (key " +
               controls[k].LimitKey() + ")";
      return false;
    }
  }
  if (options.form == "soft") {
    spec->form = SpecificationForm::kSoft;
  } else if (options.form == "nominal") {
    spec->form = SpecificationForm::kNominal;
  } else if (!options.form.empty()) {
    *error = "--form=" + options.form + ": must be nominal or soft";
    return false;
  }
  struct Reference {
    const char* flag;
    double value;
    std::array<double, kNumControls>* target;
  };
  const Reference references[] = {
      {"--regularization", options.regularization, &spec->regularization},
      {"--regularization_rate", options.regularization_rate,
       &spec->rate_regularization}};
  for (const auto& [flag, value, target] : references) {
    if (value == 0) continue;
    if (!(value > 0 && value <= 1e6)) {
      *error = std::string(flag) + "=" + FormatNumber(value) +
               ": a reference must be a positive number (deg, or deg/s) "
               "up to 1e6";
      return false;
    }
    if (spec->form != SpecificationForm::kSoft && !spec->any_limits()) {
      *error = std::string(flag) +
               ": a regularization is a term of the soft form only "
               "(--form=soft, --limits, or a recorded --trajectory)";
      return false;
    }
    target->fill(value * kDegree);
  }
  if ((spec->any_limits() || spec->form == SpecificationForm::kSoft) &&
      options.solver != "ceres") {
    *error = "--solver=" + options.solver +
             ": control limits and the soft form need --solver=ceres (the "
             "Newton solvers solve the square nominal system only)";
    return false;
  }
  return true;
}

std::string NotConverged(const InverseReport& r, double tolerance) {
  std::ostringstream message;
  message << "the periodic solve of " << r.maneuver->name()
          << " (n = " << r.elements << ") did not converge: ";
  if (r.solution->history.empty() &&
      !std::isfinite(r.solution->final_residual_max_norm)) {
    message << "the starting point cannot be evaluated";
  } else {
    message << "scaled residual max-norm "
            << r.solution->final_residual_max_norm << " > tolerance "
            << tolerance << " after " << r.solution->iterations
            << " iterations";
  }
  message << " (" << r.solution->ceres_message << "); no output written";
  return message.str();
}

// --compare and --method: the marching baselines (src/baselines/) take the
// C++ maneuvers only.
bool CheckBaselineFlags(const RunOptions& options, std::string* error) {
  if ((options.compare || options.method != "time_elements") &&
      !options.trajectory.empty()) {
    *error =
        "--trajectory: the marching baselines (--compare, --method) "
        "take only the C++ maneuvers (" +
        ManeuverNames() + ")";
    return false;
  }
  if ((options.compare || options.method != "time_elements") &&
      !options.maneuver_file.empty()) {
    *error =
        "--maneuver_file: the marching baselines (--compare, "
        "--method) take only the C++ maneuvers (" +
        ManeuverNames() + ")";
    return false;
  }
  return true;
}

// Step "load": the aircraft and the maneuver (the record, the file's at the
// period, or the C++ one) with its speeds, the grid of its constraints on
// one node (--elements may change n) and the specification flags checked.
bool LoadInverse(const RunOptions& options, const InverseSetup& setup,
                 std::unique_ptr<AircraftModel>* model,
                 std::unique_ptr<Maneuver>* maneuver, std::string* error) {
  if (!LoadModel(options, model, error)) return false;
  const AircraftModel& aircraft = **model;
  *maneuver = setup.record
                  ? MakeRecordedManeuver(aircraft, *setup.record, error)
              : setup.file ? setup.file->Make(aircraft, setup.period, error)
                           : setup.maneuver->make(aircraft, setup.period);
  if (*maneuver == nullptr ||
      !CheckManeuverSpeeds(**maneuver, error, aircraft.trim_profile().hover)) {
    return false;
  }
  for (const std::unique_ptr<Constraint>& c : (*maneuver)->constraints()) {
    const std::string problem = c->CheckGrid(setup.elements);
    if (!problem.empty()) {
      *error = problem;
      return false;
    }
  }
  Specification spec = (*maneuver)->specification();
  if (!ApplySpecificationFlags(options, aircraft, &spec, error)) return false;
  (*maneuver)->set_specification(spec);
  return true;
}

// Amplitude continuation of a maneuver file with departures, from the
// steady flight: each step's maneuver with the specification of the run
// (the file's and the flags'); *maneuver becomes the last step's.
bool SolveByAmplitude(const RunOptions& options, const InverseSetup& setup,
                      const AircraftModel& model,
                      std::unique_ptr<Maneuver>* maneuver,
                      InverseSolution* solution,
                      std::vector<ContinuationStep>* continuation,
                      std::string* error) {
  ContinuationOptions steps;
  if (options.amplitude_steps > 0) steps.steps = options.amplitude_steps;
  const ManeuverFile& file = *setup.file;
  const double period = setup.period;
  const Specification spec = (*maneuver)->specification();
  ManeuverAtAmplitude make = [&](double a, std::string* e) {
    std::unique_ptr<Maneuver> scaled = file.Make(model, period, e, a);
    if (scaled != nullptr) scaled->set_specification(spec);
    return scaled;
  };
  return SolveByContinuation(model, make, setup.elements, setup.solver, steps,
                             solution, maneuver, continuation, error);
}

// Step "solve": from the trims, or by amplitude continuation (always with
// --amplitude_steps=N, or where the solve from the trims fails).
bool SolveInverseRun(const RunOptions& options, const InverseSetup& setup,
                     const AircraftModel& model,
                     std::unique_ptr<Maneuver>* maneuver,
                     InverseSolution* solution,
                     std::vector<ContinuationStep>* continuation,
                     std::string* error) {
  const bool can_continue = setup.file != nullptr &&
                            setup.file->HasDepartures() &&
                            options.amplitude_steps >= 0;
  bool solved = false;
  if (!(can_continue && options.amplitude_steps > 0)) {
    solved = SolveInverse(model, **maneuver, setup.elements, setup.solver,
                          solution, error);
    if (!solved && !can_continue) return false;
  }
  if (!can_continue || (solved && solution->converged)) return true;
  if (!options.quiet && options.amplitude_steps == 0) {
    std::printf(
        "the solve from the trims %s: amplitude continuation from the "
        "steady flight\n",
        solved ? "did not converge" : ("failed (" + *error + ")").c_str());
  }
  return SolveByAmplitude(options, setup, model, maneuver, solution,
                          continuation, error);
}

// Step "report": the extremes and the use of the limits, the warnings and
// the summary on stdout, the run's files.
int ReportInverse(const RunOptions& options, TimePoint start,
                  const AircraftModel& model, InverseReport* report,
                  OutputFolder* output) {
  const Trajectory& trajectory = report->solution->trajectory;
  report->extremes = FindControlExtremes(trajectory);
  report->limit_use = FindControlLimitUse(
      model, report->maneuver->specification().limits, trajectory);
  WarnControlExtremes(*report);
  PrintInverseSummary(*report);
  Json summary = InverseSummaryJson(*report, SecondsSince(start));
  summary["method"] = "time_elements";
  std::string error;
  if (!WriteOutput(output, InverseFiles(*report, summary), options.plots,
                   &error)) {
    return Fail(kExitFailure, error);
  }
  if (!options.quiet) {
    std::printf(
        "wrote %s/{nodes,elements,trim_nodes,trim_elements,path}.csv, "
        "summary.json%s\n",
        options.output_dir.c_str(), options.plots ? ", plots" : "");
  }
  return kExitOk;
}

}  // namespace

int RunInverse(const RunOptions& given) {
  RunOptions options = given;
  std::string error;
  if (!CheckBaselineFlags(options, &error)) return Fail(kExitBadInput, error);
  if (options.compare) return RunCompare(options);
  if (options.method != "time_elements") return RunBaselineInverse(options);
  const auto start = Now();
  // Parse.
  InverseSetup setup;
  if (!ParseInverse(options, &setup, &error)) {
    return Fail(kExitBadInput, error);
  }
  // Without --aircraft, a maneuver file that names its aircraft flies it.
  if (options.aircraft_default && setup.file &&
      !setup.file->aircraft_path().empty()) {
    options.aircraft = setup.file->aircraft_path();
  }
  // Output folder: checked and staged before any work; then load.
  OutputFolder output;
  std::unique_ptr<AircraftModel> model;
  std::unique_ptr<Maneuver> maneuver;
  if (!output.Open(
          options.output_dir, options.overwrite,
          {options.aircraft, options.maneuver_file, options.trajectory},
          &error) ||
      !LoadInverse(options, setup, &model, &maneuver, &error)) {
    return Fail(kExitBadInput, error);
  }
  InverseReport report;
  report.options = &options;
  report.model = model.get();
  report.maneuver = maneuver.get();
  report.elements = setup.elements;
  report.period = setup.period;
  PrintInverseStart(report);
  // Solve.
  InverseSolution solution;
  std::vector<ContinuationStep> continuation;
  if (!SolveInverseRun(options, setup, *model, &maneuver, &solution,
                       &continuation, &error)) {
    return Fail(kExitFailure, error);
  }
  report.maneuver = maneuver.get();
  report.solution = &solution;
  report.continuation = &continuation;
  if (!solution.converged) {
    return Fail(kExitFailure, NotConverged(report, options.tolerance));
  }
  // Validate.
  ValidationReport validation;
  if (options.validate) {
    if (!ValidateByFlying(*model, solution.trajectory, &validation, &error)) {
      return Fail(kExitFailure, error);
    }
    report.validation = &validation;
  }
  return ReportInverse(options, start, *model, &report, &output);
}

}  // namespace ifd
