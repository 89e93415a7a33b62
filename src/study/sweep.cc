#include "ifd/study/sweep.h"

#include <atomic>
#include <cmath>
#include <exception>
#include <map>
#include <thread>

#include "ceres/rotation.h"
#include "glog/logging.h"
#include "ifd/core/input_limits.h"
#include "ifd/core/stopwatch.h"
#include "ifd/core/text.h"
#include "ifd/element/time_element.h"
#include "ifd/maneuvers/files/maneuver_file.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/force_laws.h"
#include "ifd/periodic/periodic_scales.h"
#include "ifd/periodic/problem_checks.h"
#include "ifd/solvers/solver_util.h"
#include "ifd/study/key_path.h"
#include "ifd/trim/tentative.h"

namespace ifd {

std::vector<double> EffectiveValues(const SweepContext& context,
                                    const SweepCase& c) {
  std::vector<double> values = c.values;
  for (size_t p = 0; p < values.size(); ++p) {
    if (!std::isnan(values[p])) continue;
    const SweepParameter& parameter = context.spec->parameters[p];
    switch (parameter.kind) {
      case SweepParameterKind::kPeriod:
        values[p] = context.period;
        break;
      case SweepParameterKind::kElements:
        values[p] = context.elements;
        break;
      case SweepParameterKind::kAircraftKey: {
        std::string error;
        ReadYamlNumber(context.aircraft_text, parameter.key, &values[p],
                       &error);  // checked when the sweep loads
        break;
      }
      case SweepParameterKind::kManeuverKey: {
        std::string error;
        ReadYamlNumber(context.maneuver_text, parameter.key, &values[p], &error,
                       "maneuver file");  // checked when it loads
        break;
      }
    }
  }
  return values;
}

Trajectory ContinuationStart(const Trajectory& trims,
                             const Trajectory& previous_trims,
                             const Trajectory& previous_solution,
                             const Eigen::Matrix3d& inertia) {
  CHECK_EQ(trims.num_elements(), previous_trims.num_elements());
  CHECK_EQ(trims.num_elements(), previous_solution.num_elements());
  Trajectory start = trims;
  for (size_t j = 0; j < start.nodes.size(); ++j) {
    NodeState& node = start.nodes[j];
    const NodeState& a = previous_solution.nodes[j];
    const NodeState& b = previous_trims.nodes[j];
    // q = (q_a q_b^*) q_trims: the predecessor's attitude correction.
    const double b_conj[4] = {b.q[0], -b.q[1], -b.q[2], -b.q[3]};
    double correction[4], q[4];
    ceres::QuaternionProduct(a.q.data(), b_conj, correction);
    ceres::QuaternionProduct(correction, node.q.data(), q);
    node.q = Eigen::Map<const Eigen::Vector4d>(q).normalized();
    node.x += a.x - b.x;
    node.pb += a.pb - b.pb;
  }
  for (int i = 0; i < start.num_elements(); ++i) {
    start.elements[i] +=
        previous_solution.elements[i] - previous_trims.elements[i];
  }
  MakeQuaternionsContinuous(&start);
  for (int i = 0; i < start.num_elements(); ++i) {
    FillRotationFromAttitudes(start.nodes[i].q, start.nodes[i + 1].q,
                              start.dt(i), inertia, &start.elements[i]);
  }
  return start;
}

namespace {

// Copies the values of `from` into `to` in place (the problem's parameter
// blocks point into `to`).
void CopyValues(const Trajectory& from, Trajectory* to) {
  for (size_t i = 0; i < to->elements.size(); ++i) {
    to->elements[i] = from.elements[i];
  }
  for (size_t j = 0; j < to->nodes.size(); ++j) {
    to->nodes[j].q = from.nodes[j].q;
    to->nodes[j].x = from.nodes[j].x;
    to->nodes[j].pb = from.nodes[j].pb;
  }
}

}  // namespace

// SolveInverse (src/inverse/inverse.cc) always starts from the trims or a
// coarser grid; the sweep needs a given start, and the solver files are being
// changed elsewhere, so this repeats its step 3 (the Ceres options of
// MakeSolverOptions and the record of RecordSolve) with the start chosen
// here. To be folded into SolveInverse as an InverseOptions start once both
// have landed.
bool SolveInverseFrom(const AircraftModel& model, const Maneuver& maneuver,
                      const TentativeSolution& tentative,
                      const std::vector<const Trajectory*>& starts,
                      const InverseOptions& options, InverseSolution* solution,
                      int* chosen, double* start_residual, std::string* error) {
  CHECK(!starts.empty());
  *solution = InverseSolution();
  solution->tentative = tentative;
  const auto solve_start = Now();
  // A two-point maneuver's split: its unstable directions from the
  // tentative solution, as SolveInverse finds them.
  if (!maneuver.periodic() &&
      maneuver.specification().form != SpecificationForm::kSoft) {
    InverseOptions quiet = options;
    quiet.print_iterations = false;
    if (!MeasureTwoPoint(model, maneuver, quiet, solution, error)) return false;
  }
  Trajectory& traj = solution->trajectory;
  traj = *starts[0];
  const TwoPointForm two_point{
      maneuver.boundary(),
      solution->split_measured ? &solution->unstable_directions : nullptr};
  std::unique_ptr<PeriodicProblem> periodic = PeriodicProblem::Create(
      model, maneuver, &traj, error, false, &solution->tentative.trajectory,
      ProblemLayout::kTrajectory, maneuver.periodic() ? nullptr : &two_point);
  if (periodic == nullptr) return false;
  ceres::Problem& problem = periodic->problem();
  // The start: the candidate of the smallest scaled residual max-norm.
  *chosen = 0;
  *start_residual = ResidualMaxNorm(problem);
  for (size_t k = 1; k < starts.size(); ++k) {
    CopyValues(*starts[k], &traj);
    const double r = ResidualMaxNorm(problem);
    if (r < *start_residual) {
      *start_residual = r;
      *chosen = static_cast<int>(k);
    }
  }
  CopyValues(*starts[*chosen], &traj);
  periodic.reset();  // SolvePeriodicFrom assembles its own problem
  if (!SolvePeriodicFrom(model, maneuver, options, solution, error)) {
    return false;
  }
  solution->tentative_seconds = tentative.trim_seconds + tentative.fill_seconds;
  solution->solve_seconds = SecondsSince(solve_start);
  return true;
}

bool SolveInverseFrom(const AircraftModel& model, const Maneuver& maneuver,
                      const TentativeSolution& tentative,
                      const Trajectory& start, const InverseOptions& options,
                      InverseSolution* solution, std::string* error) {
  int chosen = 0;
  double residual = 0;
  return SolveInverseFrom(model, maneuver, tentative, {&start}, options,
                          solution, &chosen, &residual, error);
}

namespace {

// The last solved case of a chain, the start of the next.
struct Predecessor {
  bool valid = false;
  int index = 0;
  Trajectory trims, solution;
};

// The inputs of one case: its period and n (the sweep's, else the
// maneuver file's), and the files' texts with the case's values patched in.
struct CaseInputs {
  double period = 0;
  double elements = 0;
  bool period_set = false, elements_set = false;  // by the sweep's keys
  std::string aircraft_text, maneuver_text;
  // "key = value, ..." of each file, for the loaders' messages.
  std::string patches, maneuver_patches;
};

// The case's parameter values (`values`, effective) into *in: the sweep's
// period and n, the files' patched texts. False with *failure when a file
// has no plain number at a key.
bool PatchCase(const SweepContext& context, const SweepCase& c,
               const std::vector<double>& values, CaseInputs* in,
               std::string* failure) {
  in->period = context.period;
  in->elements = context.elements;
  in->aircraft_text = context.aircraft_text;
  in->maneuver_text = context.maneuver_text;
  const SweepSpec& spec = *context.spec;
  for (size_t p = 0; p < spec.parameters.size(); ++p) {
    const SweepParameter& parameter = spec.parameters[p];
    const double value = values[p];
    if (parameter.kind == SweepParameterKind::kPeriod) {
      in->period = value;
      in->period_set = !std::isnan(c.values[p]);
    }
    if (parameter.kind == SweepParameterKind::kElements) {
      in->elements = value;
      in->elements_set = !std::isnan(c.values[p]);
    }
    const bool aircraft = parameter.kind == SweepParameterKind::kAircraftKey;
    if ((aircraft || parameter.kind == SweepParameterKind::kManeuverKey) &&
        !std::isnan(c.values[p])) {
      std::string error;
      std::string& patched = aircraft ? in->aircraft_text : in->maneuver_text;
      if (!PatchYamlNumber(patched, parameter.key, value, &patched, &error,
                           aircraft ? "aircraft file" : "maneuver file")) {
        *failure = parameter.name + " = " + SweepNumber(value) + ": " + error;
        return false;
      }
      std::string& list = aircraft ? in->patches : in->maneuver_patches;
      list += (list.empty() ? "" : ", ") + parameter.key + " = " +
              SweepNumber(value);
    }
  }
  return true;
}

// A maneuver file's header, before the aircraft: its period_s and elements,
// patched or not, are the case's unless the sweep gives them (ParseSweep
// refuses both). *file stays null for a registered maneuver.
bool ParseCaseManeuverFile(const SweepContext& context, CaseInputs* in,
                           std::unique_ptr<ManeuverFile>* file,
                           std::string* failure) {
  if (context.maneuver_path.empty()) return true;
  const std::string source =
      context.maneuver_path +
      (in->maneuver_patches.empty() ? "" : " with " + in->maneuver_patches);
  *file = ManeuverFile::Parse(in->maneuver_text, source,
                              context.maneuver_directory, failure);
  if (*file == nullptr) return false;
  const SweepSpec& spec = *context.spec;
  if (!in->period_set && spec.period == 0) in->period = (*file)->period();
  if (!in->elements_set && spec.elements == 0) {
    in->elements = (*file)->elements();
  }
  return true;
}

// The case's grid: n an odd integer in range (a two-point maneuver's any
// integer from 2), the period and the element length in range; *n the
// number of elements.
bool CheckCaseGrid(const CaseInputs& in, bool periodic, int* n,
                   std::string* failure) {
  const double elements = in.elements, period = in.period;
  const int smallest = periodic ? 3 : 2;
  if (!(elements == std::floor(elements) && elements >= smallest &&
        elements <= limits::kMaxElements)) {
    *failure = "elements = " + SweepNumber(elements) + ": must be " +
               (periodic ? "an odd integer in [3, " : "an integer in [2, ") +
               std::to_string(limits::kMaxElements) + "]";
    return false;
  }
  *n = static_cast<int>(elements);
  if (!(period >= limits::kMinPeriod && period <= limits::kMaxPeriod)) {
    *failure = "period = " + SweepNumber(period) + ": must be in [" +
               SweepNumber(limits::kMinPeriod) + ", " +
               SweepNumber(limits::kMaxPeriod) + "] s";
    return false;
  }
  std::string error;
  if (!CheckPeriodicGrid(*n, period, &error, periodic) ||
      !CheckProblemSize(*n, &error)) {
    *failure = "elements = " + std::to_string(*n) + ": " + error;
    return false;
  }
  const double dt = period / *n;
  if (!(dt >= limits::kMinStep && dt <= limits::kMaxStep)) {
    *failure = "the element length " + SweepNumber(dt) + " s is outside [" +
               SweepNumber(limits::kMinStep) + ", " +
               SweepNumber(limits::kMaxStep) + "] s";
    return false;
  }
  return true;
}

// The case's aircraft from its patched text, and its maneuver (from the
// file, or the registered one) with the speeds checked.
bool LoadCase(const SweepContext& context, const CaseInputs& in,
              const ManeuverFile* file, std::unique_ptr<AircraftModel>* model,
              std::unique_ptr<Maneuver>* maneuver, std::string* failure) {
  const std::string source =
      context.aircraft_path + (in.patches.empty() ? "" : " with " + in.patches);
  if (!ParseAircraftModel(in.aircraft_text, source, model, failure)) {
    return false;
  }
  if (file != nullptr) {
    *maneuver = file->Make(**model, in.period, failure);
    if (*maneuver == nullptr) return false;
  } else {
    const ManeuverInfo* info = FindManeuver(context.maneuver);
    CHECK(info != nullptr);
    *maneuver = info->make(**model, in.period);
  }
  return CheckManeuverSpeeds(**maneuver, failure,
                             (*model)->trim_profile().hover);
}

// The solve: the trims, then the periodic problem from the closer of the
// trims and the chain predecessor's continuation (result->start and
// start_residual say which); by SolveInverse where mesh sequencing applies.
bool SolveCasePeriodic(const SweepContext& context, const AircraftModel& model,
                       const Maneuver& maneuver, int n, double period,
                       const Predecessor& previous, InverseSolution* solution,
                       CaseResult* result, std::string* failure) {
  const InverseOptions& options = context.solver;
  if (options.sequencing_above > 0 && n > options.sequencing_above) {
    return SolveInverse(model, maneuver, n, options, solution, failure);
  }
  TentativeSolution tentative;
  if (!BuildTentativeSolution(model, maneuver, UniformGrid(period, n),
                              TrimOptionsOf(options), &tentative, failure)) {
    return false;
  }
  std::vector<const Trajectory*> starts = {&tentative.trajectory};
  Trajectory continued;
  if (context.continuation && previous.valid &&
      previous.trims.num_elements() == n) {
    continued = ContinuationStart(tentative.trajectory, previous.trims,
                                  previous.solution, model.body().inertia);
    starts.push_back(&continued);
  }
  int chosen = 0;
  if (!SolveInverseFrom(model, maneuver, tentative, starts, options, solution,
                        &chosen, &result->start_residual, failure)) {
    return false;
  }
  if (chosen == 1) result->start = "case " + std::to_string(previous.index);
  return true;
}

// The solve's figures into *result; false with *failure if it did not
// converge.
bool RecordSolve(const InverseSolution& solution, double tolerance,
                 CaseResult* result, std::string* failure) {
  result->converged = solution.converged;
  result->iterations = solution.iterations;
  result->final_residual = solution.final_residual_max_norm;
  result->extremes = FindControlExtremes(solution.trajectory);
  if (!solution.converged) {
    *failure = "did not converge: scaled residual max-norm " +
               FormatNumber(solution.final_residual_max_norm) +
               " > tolerance " + FormatNumber(tolerance) + " after " +
               std::to_string(solution.iterations) + " iterations";
    return false;
  }
  return true;
}

// With --validate, the controls flown by the continuous 6-DOF equations
// and the deviations into *result.
bool ValidateCase(const SweepContext& context, const AircraftModel& model,
                  const InverseSolution& solution, ValidationReport* validation,
                  CaseResult* result, std::string* failure) {
  if (!context.validate) return true;
  std::string error;
  if (!ValidateByFlying(model, solution.trajectory, validation, &error)) {
    *failure = "validation: " + error;
    return false;
  }
  result->validated = true;
  result->deviation_position = validation->continuous.max_position;
  result->deviation_attitude = validation->continuous.max_attitude;
  return true;
}

// One case: patch, load, trim, solve, validate. Fills *result; on success
// calls `done` with the artifacts, and updates *previous.
void SolveCase(const SweepContext& context, const SweepCase& c,
               Predecessor* previous, const CaseCallback& done) {
  const auto start = Now();
  CaseResult result;
  result.index = c.index;
  result.chain = c.chain;
  result.values = EffectiveValues(context, c);
  result.start = "trims";
  auto fail = [&](const std::string& reason) {
    result.failure = reason;
    result.seconds = SecondsSince(start);
    previous->valid = false;
    done(result, nullptr);
  };
  std::string failure;
  CaseInputs in;
  std::unique_ptr<ManeuverFile> file;
  int n = 0;
  std::unique_ptr<AircraftModel> model;
  std::unique_ptr<Maneuver> maneuver;
  InverseSolution solution;
  ValidationReport validation;
  if (!PatchCase(context, c, result.values, &in, &failure) ||
      !ParseCaseManeuverFile(context, &in, &file, &failure) ||
      !CheckCaseGrid(in, file == nullptr || file->periodic(), &n, &failure) ||
      !LoadCase(context, in, file.get(), &model, &maneuver, &failure) ||
      !SolveCasePeriodic(context, *model, *maneuver, n, in.period, *previous,
                         &solution, &result, &failure) ||
      !RecordSolve(solution, context.solver.tolerance, &result, &failure) ||
      !ValidateCase(context, *model, solution, &validation, &result,
                    &failure)) {
    return fail(failure);
  }
  result.seconds = SecondsSince(start);
  previous->valid = true;
  previous->index = c.index;
  previous->trims = solution.tentative.trajectory;
  previous->solution = solution.trajectory;
  CaseArtifacts artifacts;
  artifacts.model = model.get();
  artifacts.maneuver = maneuver.get();
  artifacts.solution = &solution;
  artifacts.validation = context.validate ? &validation : nullptr;
  artifacts.elements = n;
  artifacts.period = in.period;
  done(result, &artifacts);
}

}  // namespace

void RunSweepCases(const SweepContext& context,
                   const std::vector<SweepCase>& cases, int jobs,
                   const std::vector<bool>& skip, const CaseCallback& done) {
  // The chains, in order of their first case.
  std::vector<std::vector<const SweepCase*>> chains;
  std::map<int, size_t> chain_of;
  for (const SweepCase& c : cases) {
    auto [it, added] = chain_of.emplace(c.chain, chains.size());
    if (added) chains.emplace_back();
    chains[it->second].push_back(&c);
  }
  std::atomic<size_t> next{0};
  auto worker = [&]() {
    for (size_t k = next++; k < chains.size(); k = next++) {
      Predecessor previous;
      for (const SweepCase* c : chains[k]) {
        if (c->index < static_cast<int>(skip.size()) && skip[c->index]) {
          previous.valid = false;
          continue;
        }
        try {
          SolveCase(context, *c, &previous, done);
        } catch (const std::exception& e) {
          CaseResult result;
          result.index = c->index;
          result.chain = c->chain;
          result.values = EffectiveValues(context, *c);
          result.failure = std::string("internal error: ") + e.what();
          previous.valid = false;
          done(result, nullptr);
        }
      }
    }
  };
  const int threads =
      std::max(1, std::min(jobs, static_cast<int>(chains.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& thread : pool) thread.join();
}

}  // namespace ifd
