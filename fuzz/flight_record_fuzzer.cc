// libFuzzer target: the recorded-trajectory reader (ParseFlightRecord,
// --trajectory) on arbitrary bytes, and the periodic fit of what it
// accepts. They must never crash, abort or throw; an accepted record must
// satisfy the reader's documented checks.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "ifd/maneuvers/files/flight_record.h"

namespace {

void Require(bool condition) {
  if (!condition) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string error;
  ifd::FlightRecord record;
  if (!ifd::ParseFlightRecord(text, "fuzz.csv", &record, &error)) {
    Require(!error.empty() && error.size() < 4096);
    return 0;
  }
  Require(record.rows() >= 4 && record.t.front() == 0.0);
  for (int i = 1; i < record.rows(); ++i) {
    Require(record.t[i] > record.t[i - 1]);
  }
  Require(record.has[ifd::kX] && record.has[ifd::kY] && record.has[ifd::kZ]);
  Require(record.has[ifd::kRoll] || record.has[ifd::kHeading]);
  for (int c = 0; c < ifd::kNumRecordColumns; ++c) {
    if (!record.has[c]) continue;
    Require(static_cast<int>(record.value[c].size()) == record.rows());
    for (double v : record.value[c]) Require(std::isfinite(v));
  }
  // The fit the trims use, on every column; evaluated over the period.
  const int k = ifd::RecordHarmonics(record.rows());
  for (int c = 0; c < ifd::kNumRecordColumns; ++c) {
    if (!record.has[c]) continue;
    const ifd::PeriodicFit fit(record.t, record.value[c], record.period(), k,
                               nullptr);
    (void)fit.Value(0.5 * record.period());
    (void)fit.Rate(0.5 * record.period());
  }
  Require(ifd::CheckRecordForGrid(record, record.rows() - 1, &error));
  return 0;
}
