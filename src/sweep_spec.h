// A parameter sweep (issue 14): the sweep file, its cases and their slices.
//
// The sweep file (strict YAML through src/yaml_reader.h; every problem is
// reported as "<file>:<line>: <key>: <problem>"):
//
//   name: straight_roll_period_speed        # optional, for titles
//   maneuver: straight_roll                 # a registered maneuver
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
// Parameters: `period` [s], `elements`, and `aircraft.<key.path>`, any
// numeric key of the aircraft file (the file's text is patched at that
// value and loaded by the aircraft loader, which refuses a bad value with
// its own message). Values: a list [a, b, ...], {from, to, step} (from +
// k step up to `to`, which is included when it is on the grid within 1e-9
// of a step) or {from, to, count} (count evenly spaced values, ends
// included). A parameter value that no case can use (a negative period, an
// even number of elements, a mass of 0) is not a file error: that case is
// recorded as failed with the reason.
//
// The maneuver is named by `maneuver:`; a `maneuver_file:` key (maneuvers
// written in files) is meant to be a second, exclusive way (SweepManeuver).
#ifndef IFD_SRC_SWEEP_SPEC_H_
#define IFD_SRC_SWEEP_SPEC_H_

#include <string>
#include <vector>

namespace ifd {

// The values of a range or list (the `vary:` values), parsed from YAML text
// of the value alone, e.g. "{from: 3, to: 12, step: 1}" or "[1, 2]"; for
// tests and messages. False with *error naming `source`, line and key.
bool ParseSweepValues(const std::string& yaml_text, const std::string& source,
                      std::vector<double>* values, std::string* error);

// How a parameter acts on a case.
enum class SweepParameterKind { kPeriod, kElements, kAircraftKey };

struct SweepParameter {
  std::string name;  // as written: period, elements, aircraft.mass_kg
  SweepParameterKind kind = SweepParameterKind::kPeriod;
  std::string aircraft_key;  // kAircraftKey: the key path in the aircraft file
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

// The maneuver of a sweep. Today a registered name; a maneuver file would
// be a second field (exactly one of the two given).
struct SweepManeuver {
  std::string name;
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

// The aircraft file's text with the plain number at `key_path` (dotted,
// e.g. flight_condition.airspeed_m_s) replaced by `value`, in place, so
// that line numbers of the loader's messages stay those of the file. False
// with *error if the key is absent or not a plain number.
bool PatchYamlNumber(const std::string& text, const std::string& key_path,
                     double value, std::string* patched, std::string* error);
// The plain number at `key_path`.
bool ReadYamlNumber(const std::string& text, const std::string& key_path,
                    double* value, std::string* error);

// "%.12g" of a value, the format of sweep values in files.
std::string SweepNumber(double value);

}  // namespace ifd

#endif  // IFD_SRC_SWEEP_SPEC_H_
