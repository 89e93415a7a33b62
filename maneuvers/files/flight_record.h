// A recorded trajectory as the prescribed motion (--trajectory=FILE.csv,
// docs/maneuvers.md "Trajectories from data"): flight-test or simulator
// records inverted for the controls that fly them.
//
// The file is a CSV table with a header row (src/io/csv.h ReadCsv):
//   t         time [s], strictly increasing (required)
//   x, y, z   inertial position, north-east-down [m] (required, all three)
//   roll, pitch, heading
//             3-2-1 Euler angles [deg] (any subset; roll or heading needed:
//             the trims' piloting condition)
//   airspeed  |v| [m/s] (optional)
// The record spans one period: T = t_last - t_first, its first and last
// rows the same point of the cycle (the angles modulo 360 deg, the
// position up to the maneuver's offset, which the record gives). Times are
// shifted to start at 0 and need not match the element grid.
//
// The maneuver made from it:
// - prescribes each column at the grid's nodes (airspeed at mid-element),
//   interpolated linearly between records (exact where a record falls on a
//   node): x, y, z as the path constraint (3 per node), each angle its own
//   constraint (roll_angle, pitch_angle, heading), airspeed;
// - seeds the trims from a least-squares periodic Fourier fit of the
//   columns (a mean, a drift over the period: the offset, or 360 deg times
//   the turns of roll or heading; and K harmonics, K chosen by generalized
//   cross-validation up to min(16, (N - 3) / 4) for N records), whose
//   analytic rates give the trims' velocity and angular velocity (as a
//   maneuver file's: the path's turn rate plus the roll rate about the
//   velocity) and which filters measurement noise out of them;
// - is posed in the soft form by default (six outputs or more per node for
//   four controls: a redundant specification; docs/method.md section 10).
#ifndef IFD_MANEUVERS_FILES_FLIGHT_RECORD_H_
#define IFD_MANEUVERS_FILES_FLIGHT_RECORD_H_

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "ifd/core/trajectory.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"

namespace ifd {

// The columns a record may have besides t, in the order of the constraints
// the maneuver adds.
enum RecordColumn { kX, kY, kZ, kRoll, kPitch, kHeading, kAirspeed };
constexpr int kNumRecordColumns = 7;

struct FlightRecord {
  std::string source;     // the file (for messages)
  std::vector<double> t;  // [s], from 0
  // Per column, present or not, and its values in SI (m, rad, m/s); the
  // angles unwrapped (a step over 180 deg between rows is a wrap).
  std::array<bool, kNumRecordColumns> has{};
  std::array<std::vector<double>, kNumRecordColumns> value;
  double period() const { return t.back() - t.front(); }
  int rows() const { return static_cast<int>(t.size()); }
};

// The column names of the file, in RecordColumn order ("x", ..., "airspeed").
const std::array<const char*, kNumRecordColumns>& RecordColumnNames();

// Reads and checks a record: false with *error naming the file (and the
// line or column) and the problem: unreadable or malformed CSV, an unknown
// or missing column (t, x, y, z; roll or heading), fewer than 4 rows,
// times not strictly increasing, a pitch at or beyond +-90 deg, an
// airspeed outside the limits of src/core/input_limits.h, angles that do not
// close over the period (roll and heading to a whole number of turns
// within 10 deg, pitch within 10 deg). ParseFlightRecord: the same on text.
bool ReadFlightRecord(const std::string& path, FlightRecord* record,
                      std::string* error);

// "" if the record's velocity closes over its span (the straight-line fits
// of its first and last quarter-second, or 3 rows, within 2 % of the mean
// speed and 1 m/s), else what does not close: a record is posed as a
// periodic problem, whose closure then bends the fit (docs/maneuvers.md,
// "Trajectories from data").
std::string RecordClosureWarning(const FlightRecord& record);
bool ParseFlightRecord(const std::string& text, const std::string& source,
                       FlightRecord* record, std::string* error);

// The record of a flown trajectory, one row per node: t and the node's x,
// y, z [m] and 3-2-1 roll, pitch, heading [deg] (%.17g), plus each node's
// own airspeed |lb / m| [m/s] when `airspeed` (mass m). The inverse of
// ParseFlightRecord up to the angles' unwrapping.
std::string FlightRecordCsv(const Trajectory& trajectory, bool airspeed = false,
                            double mass = 1.0);

// Checks that a record can prescribe a grid of n elements: at least n + 1
// rows (one per node); false with *error naming the file.
bool CheckRecordForGrid(const FlightRecord& record, int n, std::string* error);

// The least-squares periodic fit of one column at times t in [0, T]:
//   y(t) = c_0 + d t / T + sum_k (a_k cos(2 pi k t / T) + b_k sin(...)),
// with the drift d given (fixed_drift) or fitted. Value, first and second
// derivatives.
class PeriodicFit {
 public:
  PeriodicFit() = default;
  PeriodicFit(const std::vector<double>& t, const std::vector<double>& y,
              double period, int harmonics, const double* fixed_drift);
  double Value(double t) const { return Evaluate(t, 0); }
  double Rate(double t) const { return Evaluate(t, 1); }
  double Acceleration(double t) const { return Evaluate(t, 2); }
  double drift() const { return drift_; }
  int harmonics() const { return static_cast<int>(a_.size()); }

  // The fit whose number of harmonics K in [1, max_harmonics] minimizes
  // the generalized cross-validation score N RSS / (N - p)^2 (p the
  // coefficients fitted; Craven & Wahba 1979): the harmonics the data
  // support above their noise.
  static PeriodicFit ByCrossValidation(const std::vector<double>& t,
                                       const std::vector<double>& y,
                                       double period, int max_harmonics,
                                       const double* fixed_drift);

 private:
  double Evaluate(double t, int derivative) const;
  double period_ = 1;
  double mean_ = 0, drift_ = 0;
  std::vector<double> a_, b_;
};

// The most harmonics of the fits for N records: min(16, (N - 3) / 4), at
// least 1.
int RecordHarmonics(int rows);

// The maneuver that prescribes the record (see above). The specification's
// form is soft; nullptr with *error if the record cannot pose one.
std::unique_ptr<Maneuver> MakeRecordedManeuver(const AircraftModel& aircraft,
                                               const FlightRecord& record,
                                               std::string* error);

}  // namespace ifd

#endif  // IFD_MANEUVERS_FILES_FLIGHT_RECORD_H_
