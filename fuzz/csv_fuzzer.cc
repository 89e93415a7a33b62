// libFuzzer target: the CSV readers from text (ParseCsv, ParseControls,
// ParseInitialNode) on arbitrary bytes. They must never crash, abort or
// throw; what they accept must satisfy their documented checks.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ifd/core/input_limits.h"
#include "ifd/io/csv.h"
#include "ifd/report/trajectory_files.h"

namespace {

ifd::RigidBody A4dBody() {
  ifd::RigidBody body;
  body.mass = 7973.26;
  body.inertia << 10968.57, 0, -1762.56, 0, 35115.68, 0, -1762.56, 0, 39589.88;
  return body;
}

void Require(bool condition) {
  if (!condition) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string error;
  ifd::CsvTable table;
  if (ifd::ParseCsv(text, "fuzz.csv", &table, &error)) {
    Require(!table.columns.empty() && !table.rows.empty());
    for (const std::vector<double>& row : table.rows) {
      Require(row.size() == table.columns.size());
      for (double value : row) Require(std::isfinite(value));
    }
  } else {
    Require(!error.empty() && error.size() < 4096);
  }
  std::vector<double> t;
  std::vector<Eigen::Vector4d> controls;
  error.clear();
  if (ifd::ParseControls(text, "fuzz.csv", &t, &controls, &error)) {
    Require(t.size() == controls.size() + 1);
    for (size_t i = 0; i + 1 < t.size(); ++i) {
      Require(t[i + 1] - t[i] >= ifd::limits::kMinStep);
    }
  } else {
    Require(!error.empty() && error.size() < 4096);
  }
  ifd::NodeState node;
  double t0 = 0;
  error.clear();
  if (ifd::ParseInitialNode(text, "fuzz.csv", A4dBody(), &node, &t0, &error)) {
    Require(std::abs(node.q.norm() - 1.0) < 1e-12);
    Require(node.x.allFinite() && node.pb.allFinite() && std::isfinite(t0));
  } else {
    Require(!error.empty() && error.size() < 4096);
  }
  return 0;
}
