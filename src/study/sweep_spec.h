// A parameter sweep (docs/sweeps.md): the sweep file, its cases and their
// slices.
//
// The sweep file (strict YAML through src/io/yaml_reader.h; every problem is
// reported as "<file>:<line>: <key>: <problem>"):
//
//   name: straight_roll_period_speed        # optional, for titles
//   maneuver: straight_roll                 # a registered maneuver, or the
//                                           # name of a shipped maneuver
//                                           # file (data/maneuvers/NAME.yaml)
//   maneuver_file: ../maneuvers/x.yaml      # or: a maneuver file, relative
//                                           # to this file (or a shipped
//                                           # file's plain name); exactly
//                                           # one of the two
//   aircraft: ../aircraft/a4d.yaml          # optional, relative to this
//                                           # file; default: --aircraft
//   elements: 61                            # optional fixed values; 0 or
//   period: 6                               # absent: the maneuver's
//   vary:                                   # the Cartesian product, in file
//     period: {from: 3, to: 12, count: 20}  # order (the last key varies
//     aircraft.flight_condition.airspeed_m_s: {from: 150, to: 230, step: 8}
//   cases:                                  # optional explicit cases, after
//     - {period: 6, aircraft.mass_kg: 9000} # the product
//   limits:                                 # optional reference limits per
//     aileron: 25                           # control, display units: a
//     rudder: 30                            # number is +-L, [lo, hi] a range
//     throttle: [0, 1]                      # (fraction controls default to
//                                           # [0, 1])
//
// Parameters: `period` [s], `elements`, `aircraft.<key.path>`, any numeric
// key of the aircraft file, and `maneuver.<key.path>`, any numeric key of
// the maneuver file (when the maneuver is a file). A key path is the path
// the loaders print in their messages: keys joined by dots, list items by
// [k] from 0, e.g. maneuver.motion.position[1].cosine_bump.amplitude or
// maneuver.offset_m[0]. The file's text is patched at that value in place
// and loaded by the file's own loader, which refuses a bad value with its
// message. A key that the file does not have, or that is not a plain
// number there, is refused before any solve. `maneuver.period_s` and
// `maneuver.elements` stand for `period` and `elements` (they may not be
// given together). Values: a list [a, b, ...], {from, to, step} (from +
// k step up to `to`, which is included when it is on the grid within 1e-9
// of a step) or {from, to, count} (count evenly spaced values, ends
// included). A parameter value that no case can use (a negative period, an
// even number of elements, a mass of 0, a bump that ends after the period)
// is not a file error: that case is recorded as failed with the reason.
#ifndef IFD_STUDY_SWEEP_SPEC_H_
#define IFD_STUDY_SWEEP_SPEC_H_

#include <string>
#include <vector>

// The parameters' key paths (SweepParameter::key) and their reading and
// patching of a file's text.
#include "ifd/study/key_path.h"

namespace ifd {

// The values of a range or list (the `vary:` values), parsed from YAML text
// of the value alone, e.g. "{from: 3, to: 12, step: 1}" or "[1, 2]"; for
// tests and messages. False with *error naming `source`, line and key.
bool ParseSweepValues(const std::string& yaml_text, const std::string& source,
                      std::vector<double>* values, std::string* error);

// How a parameter acts on a case.
enum class SweepParameterKind {
  kPeriod,
  kElements,
  kAircraftKey,
  kManeuverKey
};

struct SweepParameter {
  std::string name;  // as written: period, elements, aircraft.mass_kg
  SweepParameterKind kind = SweepParameterKind::kPeriod;
  std::string key;  // kAircraftKey, kManeuverKey: the key path in the file
  // Where the parameter is first written, for messages: its line (1-based)
  // and key path in the sweep file (e.g. vary.maneuver.period_s).
  int line = 0;
  std::string path;
};

struct SweepAxis {
  int parameter = 0;  // index into SweepSpec::parameters
  std::vector<double> values;
};

// A reference limit of one control, in its display units (deg, or a
// fraction): the control's use is the fraction of the way from 0 to the
// limit it goes (see ControlUse).
struct ControlLimit {
  std::string control;
  double lower = 0, upper = 0;  // lower <= 0 <= upper, lower < upper
};

// The fraction of its reference limit a control with extremes [min, max]
// uses: max(max / upper, min / lower) over the bounds that are not 0; past
// a bound of 0 (a throttle below 0) 1 plus the excess over the range.
double ControlUse(const ControlLimit& limit, double min, double max);

// The maneuver of a sweep: exactly one of `maneuver:` (a registered
// maneuver, else a shipped maneuver file of that name) and
// `maneuver_file:` (a path, resolved from the sweep file's folder, or the
// plain name of a shipped file), resolved to a file or a registered
// maneuver when the sweep loads (src/app/run_sweep.cc).
struct SweepManeuver {
  std::string name;  // maneuver:
  std::string file;  // maneuver_file:, resolved when a path
  int line = 0;      // where it is given
};

struct SweepSpec {
  std::string source;  // the file, for messages
  std::string text;    // the file's text (sweep.json keeps it)
  std::string name;
  SweepManeuver maneuver;
  std::string aircraft;  // resolved path; empty: --aircraft
  double period = 0;     // fixed values; 0: the maneuver's default
  int elements = 0;
  std::vector<SweepParameter> parameters;  // vary keys, then cases-only keys
  std::vector<SweepAxis> axes;             // vary, file order
  // Explicit cases: one value per parameter, NaN where the case does not
  // set it (the fixed value applies).
  std::vector<std::vector<double>> explicit_cases;
  std::vector<ControlLimit> limits;  // as given (without the defaults)
  int ProductSize() const;
  int NumCases() const {
    return ProductSize() + static_cast<int>(explicit_cases.size());
  }
};

// Parses a sweep file's text; `source` is its path (relative aircraft paths
// are resolved from its folder). Checks everything that does not need the
// aircraft: structure, keys, numbers, ranges, at most kMaxSweepCases cases.
bool ParseSweep(const std::string& text, const std::string& source,
                SweepSpec* spec, std::string* error);
bool ReadSweepFile(const std::string& path, SweepSpec* spec,
                   std::string* error);

constexpr int kMaxSweepCases = 1000000;

// One case: its index in the sweep (product cases first, row-major, the
// last axis fastest; then the explicit cases) and the value of every
// parameter (NaN: not set, the fixed value applies).
struct SweepCase {
  int index = 0;
  std::vector<double> values;
  // Continuation: cases of one chain run in order on one thread, each
  // starting from its predecessor's solution when that is closer than the
  // trims. A chain is a run of at most kMaxChainLength consecutive cases
  // along the last axis (lines longer than that are cut into even pieces);
  // each explicit case is a chain of its own. Chains depend on the sweep
  // only, so that every slice and every --jobs gives the same results.
  int chain = 0;
  bool chain_start = true;  // first of its chain
};
constexpr int kMaxChainLength = 12;

std::vector<SweepCase> MakeSweepCases(const SweepSpec& spec);
int NumChains(const std::vector<SweepCase>& cases);

// --shard=K/N: 0 <= K < N. False with *error naming the flag.
bool ParseShard(const std::string& text, int* k, int* n, std::string* error);
// The K-th of N deterministic slices: the cases whose chain % N == K.
bool InShard(const SweepCase& c, int k, int n);

// "%.12g" of a value, the format of sweep values in files.
std::string SweepNumber(double value);

}  // namespace ifd

#endif  // IFD_STUDY_SWEEP_SPEC_H_
