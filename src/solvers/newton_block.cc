#include "ifd/solvers/newton_block.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <thread>

#include "Eigen/Core"
#include "Eigen/LU"
#include "ceres/cost_function.h"
#include "ceres/manifold.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/core/stopwatch.h"
#include "ifd/element/element_jacobian.h"
#include "ifd/solvers/element_block_system.h"

namespace ifd {
namespace internal {
namespace {

// Gaussian elimination with partial pivoting of the first kPivots columns
// of the kRows x kCols row-major matrix a (the right-hand side is one of its
// columns): rows are swapped in place, so that on return rows 0..kPivots-1
// hold the upper-triangular pivot rows and rows kPivots.. the reduced
// system (their pivot columns are left stale: they are zero). False on a
// zero or non-finite pivot.
template <int kRows, int kCols, int kPivots>
inline __attribute__((always_inline)) bool EliminateColumns(double* a) {
  for (int c = 0; c < kPivots; ++c) {
    int p = c;
    double best = std::abs(a[c * kCols + c]);
    for (int r = c + 1; r < kRows; ++r) {
      const double v = std::abs(a[r * kCols + c]);
      if (v > best) best = v, p = r;
    }
    if (!(best > 0.0) || !std::isfinite(best)) return false;
    if (p != c) {
      std::swap_ranges(a + c * kCols + c, a + c * kCols + kCols,
                       a + p * kCols + c);
    }
    const double* pivot = a + c * kCols;
    const double inverse = 1.0 / pivot[c];
    for (int r = c + 1; r < kRows; ++r) {
      double* row = a + r * kCols;
      const double l = row[c] * inverse;
      if (l == 0.0) continue;  // structural zeros are common
      for (int k = c + 1; k < kCols; ++k) row[k] -= l * pivot[k];
    }
  }
  return true;
}

// The two eliminations of the solve, compiled for x86-64-v3 (AVX2, FMA) and for
// the baseline x86-64 and chosen at load time by the CPU (GCC/Clang
// function multiversioning): the row updates are most of a Newton
// iteration, and the wider vectors halve them on the machines that have
// them (measured in docs/performance.md section 5).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define IFD_CPU_DISPATCH \
  __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define IFD_CPU_DISPATCH
#endif

IFD_CPU_DISPATCH bool EliminateElementColumns(double* a) {
  return EliminateColumns<kGroupRows, kWidth, kElementSize>(a);
}

IFD_CPU_DISPATCH bool EliminateNodeColumns(double* a) {
  return EliminateColumns<2 * kNodeSize, kChainWidth, kNodeSize>(a);
}

// out := U^{-1} A for the kN x kN upper triangle U of the row-major rows
// u (stride kStride) and their kCount columns A from column kFirst on
// (out: kN x kCount, row-major).
template <int kN, int kStride, int kFirst, int kCount>
void BackSolveColumns(const double* u, double* out) {
  for (int r = kN - 1; r >= 0; --r) {
    const double* row = u + r * kStride;
    double* o = out + r * kCount;
    for (int c = 0; c < kCount; ++c) o[c] = row[kFirst + c];
    for (int k = r + 1; k < kN; ++k) {
      const double l = row[k];
      const double* ok = out + k * kCount;
      for (int c = 0; c < kCount; ++c) o[c] -= l * ok[c];
    }
    const double inverse = 1.0 / row[r];
    for (int c = 0; c < kCount; ++c) o[c] *= inverse;
  }
}

}  // namespace

bool ElementBlockSystem::EvaluateGroup(int i, double* residuals, double* g,
                                       double* scratch) {
  double* r = residuals + kGroupRows * i;
  const bool linearize = g != nullptr;
  if (linearize) {
    // (a)-(e) write all their columns; the constraints only theirs.
    for (int row = kElementEquationRows; row < kGroupRows; ++row) {
      std::fill(g + row * kWidth, g + row * kWidth + C::kSize, 0.0);
    }
    const ElementBlocks blocks = BlocksOfElement(trajectory_, i, true);
    if (!ElementEquationsJacobian(model_, trajectory_->dt(i), blocks, kWidth,
                                  g)) {
      return false;
    }
    if (i == 0) {
      // x_0 is held: group 0's node-i position columns are those of x_n
      // (z_0), which its element equations do not touch.
      for (int row = 0; row < kElementEquationRows; ++row) {
        double* x = g + row * kWidth + C::kNode + C::kPosition;
        std::fill(x, x + 3, 0.0);
      }
    }
  }
  double plus[4 * 3];
  for (int k = group_begin_[i]; k < group_begin_[i + 1]; ++k) {
    const Term& t = terms_[k];
    const bool constraint = t.row >= kElementEquationRows;
    if (!linearize || !constraint) {
      if (!t.cost->Evaluate(t.parameters.data(), r + t.row, nullptr)) {
        return false;
      }
      continue;
    }
    // A constraint's Jacobian, ambient, then into the tangent columns.
    std::array<double*, kMaxBlocks> jacobians{};
    double* next = scratch;
    for (int p = 0; p < t.num_parameters; ++p) {
      if (t.column[p] < 0) continue;
      jacobians[p] = next;
      next += t.num_residuals * t.size[p];
    }
    if (!t.cost->Evaluate(t.parameters.data(), r + t.row, jacobians.data())) {
      return false;
    }
    for (int p = 0; p < t.num_parameters; ++p) {
      if (t.column[p] < 0) continue;
      const double* a = jacobians[p];
      if (t.quaternion[p]) {
        quaternion_manifold_->PlusJacobian(t.parameters[p], plus);
      }
      for (int row = 0; row < t.num_residuals; ++row) {
        double* out = g + (t.row + row) * kWidth + t.column[p];
        const double* a_row = a + row * t.size[p];
        if (!t.quaternion[p]) {
          for (int c = 0; c < t.size[p]; ++c) out[c] = a_row[c];
          continue;
        }
        for (int c = 0; c < 3; ++c) {
          double sum = 0.0;
          for (int q = 0; q < 4; ++q) sum += a_row[q] * plus[3 * q + c];
          out[c] = sum;
        }
      }
    }
  }
  return true;
}

bool ElementBlockSystem::Evaluate(bool linearize, double* residuals) {
  if (!linearize) {
    std::vector<char> ok(std::max(1, num_threads_), 1);
    ParallelChunks(n_, num_threads_, [&](int begin, int end, int thread) {
      std::vector<double> scratch(kGroupRows * kElementSize * kMaxBlocks);
      for (int i = begin; i < end; ++i) {
        if (!EvaluateGroup(i, residuals, nullptr, scratch.data())) {
          ok[thread] = 0;
          return;
        }
      }
    });
    return std::all_of(ok.begin(), ok.end(), [](char c) { return c != 0; });
  }
  // Linearize and factor in one pass (one thread: the cycle's elimination
  // is sequential): each group's block is evaluated into a buffer that
  // stays in cache, -r is its right-hand side, and only its pivot rows
  // are stored. Measured, the separate passes (Jacobian into n blocks,
  // then the elimination over them) made the solve memory-bound beyond
  // n = 1001 (13.6 against 8.2 us per element and iteration at 10001).
  if (factors_.data() == nullptr) {
    factors_.Allocate(static_cast<size_t>(n_) * kFactorSize);
    // Beyond the last-level cache the rows are read back only by the back
    // substitution, long after: stream them past the cache (no read for
    // ownership of the lines written).
    stream_ = static_cast<size_t>(n_) * kFactorSize * sizeof(double) >
              kStreamAboveBytes;
  }
  folded_.resize(static_cast<size_t>(kGroupRows) * n_);
  factor_error_.clear();
  alignas(64) double g[kGroupRows * kWidth];
  std::vector<double> scratch(kGroupRows * kElementSize * kMaxBlocks);
  for (int i = 0; i < n_; ++i) {
    if (!EvaluateGroup(i, residuals, g, scratch.data())) return false;
    if (!factor_error_.empty()) continue;  // residuals only, for the caller
    for (int row = 0; row < kGroupRows; ++row) {
      const double b = -residuals[kGroupRows * i + row];
      g[row * kWidth + kRhs] = b;
      folded_[kGroupRows * i + row] = b;
    }
    Factor(i, g);
  }
  if (factor_error_.empty()) {
    // The last 12 rows: z_0 alone.
    Eigen::Matrix<double, kNodeSize, kNodeSize> m;
    for (int row = 0; row < kNodeSize; ++row) {
      for (int c = 0; c < kNodeSize; ++c) {
        m(row, c) = carried_[row * kChainWidth + 2 * kNodeSize + c];
      }
      closing_rhs_[row] = carried_[row * kChainWidth + kChainRhs];
    }
    closing_.compute(m);
#if defined(__SSE2__)
    if (stream_) _mm_sfence();  // the streamed rows, before Solve reads them
#endif
  }
  return true;
}

bool ElementBlockSystem::Factor(int i, double* g) {
  if (!EliminateElementColumns(g)) {
    factor_error_ = "singular Jacobian: the element unknowns of element " +
                    std::to_string(i);
    return false;
  }
  alignas(16) double map[kElementMapSize + 1];
  BackSolveColumns<kElementSize, kWidth, C::kNode, kMapWidth>(g, map);
  map[kElementMapSize] = 0.0;
  StoreRows(map, kElementMapSize + 1, ElementMap(i));
  const double* reduced = g + kElementSize * kWidth;  // 12 rows
  double* carried = carried_.data();
  if (i == 0) {
    std::fill(carried, carried + kNodeSize * kChainWidth, 0.0);
    for (int row = 0; row < kNodeSize; ++row) {
      const double* src = reduced + row * kWidth;
      double* dst = carried + row * kChainWidth;
      for (int c = 0; c < kNodeSize; ++c) {
        dst[c] = src[C::kNextNode + c];              // z_1
        dst[2 * kNodeSize + c] = src[C::kNode + c];  // z_0
      }
      dst[kChainRhs] = src[kRhs];
    }
    return true;
  }
  // The 24 rows that touch z_i: the carried ones and group i's reduced
  // ones, [z_i | z_{i+1} | z_0 | rhs] (z_{i+1} is z_0 for the last group).
  const bool last = i == n_ - 1;
  alignas(64) double work[2 * kNodeSize * kChainWidth];
  std::copy(carried, carried + kNodeSize * kChainWidth, work);
  for (int row = 0; row < kNodeSize; ++row) {
    const double* src = reduced + row * kWidth;
    double* dst = work + (kNodeSize + row) * kChainWidth;
    std::fill(dst, dst + kChainWidth, 0.0);
    for (int c = 0; c < kNodeSize; ++c) {
      dst[c] = src[C::kNode + c];
      dst[(last ? 2 : 1) * kNodeSize + c] += src[C::kNextNode + c];
    }
    dst[kChainRhs] = src[kRhs];
  }
  if (!EliminateNodeColumns(work)) {
    factor_error_ = "singular Jacobian: the cycle at node " + std::to_string(i);
    return false;
  }
  // The pivot rows of z_i are kept; the rest is carried with z_{i+1} as
  // the current node.
  alignas(16) double node_map[kNodeMapSize];
  BackSolveColumns<kNodeSize, kChainWidth, kNodeSize, kMapWidth>(work,
                                                                 node_map);
  StoreRows(node_map, kNodeMapSize, NodeMap(i));
  for (int row = 0; row < kNodeSize; ++row) {
    const double* src = work + (kNodeSize + row) * kChainWidth;
    double* dst = carried + row * kChainWidth;
    for (int c = 0; c < kNodeSize; ++c) {
      dst[c] = src[kNodeSize + c];
      dst[kNodeSize + c] = 0.0;
      dst[2 * kNodeSize + c] = src[2 * kNodeSize + c];
    }
    dst[kChainRhs] = src[kChainRhs];
  }
  return true;
}

bool ElementBlockSystem::Solve(double* b, std::string* error) {
  const int n = n_;
  if (!factor_error_.empty()) {
    *error = factor_error_;
    return false;
  }
  // The factorization already holds the right-hand side it was given.
  if (folded_.size() != static_cast<size_t>(kGroupRows) * n ||
      !std::equal(folded_.begin(), folded_.end(), b)) {
    *error =
        "internal: Solve's right-hand side is not -r of the last "
        "linearization";
    return false;
  }
  if (dz_.empty()) dz_.resize(static_cast<size_t>(n) * kNodeSize);
  Eigen::Map<Eigen::Matrix<double, kNodeSize, 1>> z0(dz_.data());
  z0 = closing_.solve(closing_rhs_);
  if (!z0.allFinite()) {
    *error = "singular Jacobian: the cycle's closing block";
    return false;
  }
  // Backward: node i, then element i (it needs z_i and z_{i+1}); element
  // 0 last. The element steps overwrite b's consumed right-hand side.
  // y := m - M [u; w] for a map's rows [M | m].
  auto apply = [](const double* map, int rows, const double* u, const double* w,
                  double* y) {
    for (int row = 0; row < rows; ++row) {
      const double* m = map + row * kMapWidth;
      double s = m[2 * kNodeSize];
      for (int c = 0; c < kNodeSize; ++c) {
        s -= m[c] * u[c] + m[kNodeSize + c] * w[c];
      }
      y[row] = s;
    }
  };
  auto element_step = [&](int i) {
    apply(ElementMap(i), kElementSize, dz_.data() + kNodeSize * i,
          dz_.data() + kNodeSize * ((i + 1) % n), b + kElementSize * i);
  };
  for (int i = n - 1; i >= 1; --i) {
    apply(NodeMap(i), kNodeSize, dz_.data() + kNodeSize * ((i + 1) % n),
          z0.data(), dz_.data() + kNodeSize * i);
    element_step(i);
  }
  element_step(0);
  std::copy(dz_.begin(), dz_.end(), b + kElementSize * n);
  return true;
}

// The unknowns' values, in the order of dx: elements, then per node
// (q, pb, x) with node 0's x being x_n.
void ElementBlockSystem::Save() {
  saved_.clear();
  Trajectory& t = *trajectory_;
  for (int i = 0; i < n_; ++i) {
    saved_.insert(saved_.end(), t.elements[i].data(),
                  t.elements[i].data() + kElementSize);
  }
  for (int j = 0; j < n_; ++j) {
    const NodeState& node = t.nodes[j];
    saved_.insert(saved_.end(), node.q.data(), node.q.data() + 4);
    saved_.insert(saved_.end(), node.pb.data(), node.pb.data() + 6);
    const Eigen::Vector3d& x = t.nodes[j == 0 ? n_ : j].x;
    saved_.insert(saved_.end(), x.data(), x.data() + 3);
  }
}

bool ElementBlockSystem::Update(const double* dx, double alpha) {
  Trajectory& t = *trajectory_;
  const double* s = saved_.data();
  for (int i = 0; i < n_; ++i, s += kElementSize, dx += kElementSize) {
    for (int k = 0; k < kElementSize; ++k) {
      t.elements[i][k] = s[k] + alpha * dx[k];
    }
  }
  for (int j = 0; j < n_; ++j, s += 13, dx += kNodeSize) {
    NodeState& node = t.nodes[j];
    const double d[3] = {alpha * dx[0], alpha * dx[1], alpha * dx[2]};
    if (!quaternion_manifold_->Plus(s, d, node.q.data())) return false;
    for (int k = 0; k < 6; ++k) node.pb[k] = s[4 + k] + alpha * dx[3 + k];
    Eigen::Vector3d& x = t.nodes[j == 0 ? n_ : j].x;
    for (int k = 0; k < 3; ++k) x[k] = s[10 + k] + alpha * dx[9 + k];
  }
  return true;
}

void ElementBlockSystem::Restore() {
  Trajectory& t = *trajectory_;
  const double* s = saved_.data();
  for (int i = 0; i < n_; ++i, s += kElementSize) {
    std::copy(s, s + kElementSize, t.elements[i].data());
  }
  for (int j = 0; j < n_; ++j, s += 13) {
    std::copy(s, s + 4, t.nodes[j].q.data());
    std::copy(s + 4, s + 10, t.nodes[j].pb.data());
    std::copy(s + 10, s + 13, t.nodes[j == 0 ? n_ : j].x.data());
  }
}

}  // namespace internal

std::unique_ptr<SquareNewtonSystem> MakeElementBlockSystem(
    const AircraftModel& model, const PeriodicStructure& structure,
    int num_threads, std::string* reason) {
  CHECK(structure.trajectory != nullptr &&
        (structure.problem != nullptr || structure.listed != nullptr));
  auto system = std::make_unique<internal::ElementBlockSystem>(
      model, structure.trajectory, num_threads);
  if (!system->Init(structure, reason)) return nullptr;
  return system;
}

bool SolveNewtonBlock(const NewtonLuOptions& options,
                      const AircraftModel& model,
                      const PeriodicStructure& structure,
                      ResidualMaxNormMonitor* monitor,
                      ceres::Solver::Summary* summary, std::string* fallback) {
  const auto start = Now();
  std::string reason;
  std::unique_ptr<SquareNewtonSystem> system =
      MakeElementBlockSystem(model, structure, options.num_threads, &reason);
  if (fallback != nullptr) *fallback = reason;
  if (system == nullptr) {
    if (structure.problem == nullptr) {
      summary->message = "newton_block does not fit the problem: " + reason;
      return false;
    }
    return SolveNewtonLu(options, structure.problem, monitor, summary);
  }
  SolveSquareNewton(options, system.get(), monitor, start, summary);
  return true;
}

}  // namespace ifd
