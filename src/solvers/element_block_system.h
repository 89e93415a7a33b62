// The element-block system of newton_block (src/solvers/newton_block.h),
// internal to the solver and shared by its two files: the set-up that
// classifies a periodic problem's residual blocks into one group per element
// (src/solvers/element_block_setup.cc), and the evaluation, elimination and
// back substitution (src/solvers/newton_block.cc).
#ifndef IFD_SOLVERS_ELEMENT_BLOCK_SYSTEM_H_
#define IFD_SOLVERS_ELEMENT_BLOCK_SYSTEM_H_

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "Eigen/LU"
#include "ceres/cost_function.h"
#include "ceres/manifold.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/element/element_jacobian.h"
#include "ifd/solvers/newton_block.h"

#ifdef __linux__
#include <sys/mman.h>
#endif
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace ifd {
namespace internal {

using C = ElementColumns;

constexpr int kGroupRows = 25;  // 21 element equations + 4 constraints
constexpr int kNodeSize = C::kNodeSize;
// A group's block: the 37 tangent columns and the right-hand side.
constexpr int kWidth = C::kSize + 1;
constexpr int kRhs = C::kSize;
constexpr int kElementSize = ElementLayout::kSize;
// The cycle's work rows: [z_i | z_{i+1} | z_0 | rhs].
constexpr int kChainWidth = 3 * kNodeSize + 1;
constexpr int kChainRhs = 3 * kNodeSize;
constexpr int kMaxBlocks = 4;  // parameter blocks of a constraint term
constexpr int kElementTerms =
    4;  // (a)+(b), (c), (d), (e): a group's first terms

// An uninitialized array of doubles for the groups' maps (5 kB per
// element: 500 MB at n = 100001), on transparent huge pages where Linux
// offers them: measured, the first-touch page faults of 4 kB pages took 13 %
// of a solve at n = 10001 on the reference machine.
class LargeBuffer {
 public:
  LargeBuffer() = default;
  LargeBuffer(const LargeBuffer&) = delete;
  LargeBuffer& operator=(const LargeBuffer&) = delete;
  ~LargeBuffer() { std::free(data_); }
  void Allocate(size_t count) {
    constexpr size_t kHugePage = size_t{2} << 20;
    const size_t bytes =
        (count * sizeof(double) + kHugePage - 1) / kHugePage * kHugePage;
    data_ = static_cast<double*>(std::aligned_alloc(kHugePage, bytes));
    CHECK(data_ != nullptr) << "out of memory (" << bytes << " bytes)";
#ifdef MADV_HUGEPAGE
    madvise(data_, bytes, MADV_HUGEPAGE);  // a hint; failure is harmless
#endif
  }
  double* data() { return data_; }

 private:
  double* data_ = nullptr;
};

// One residual block as the group evaluates it.
// (Small integers: 56 bytes a term, 8 terms an element.)
struct Term {
  const ceres::CostFunction* cost = nullptr;
  std::array<double*, kMaxBlocks> parameters{};
  // Per parameter: the first tangent column within the group (-1: held),
  // its ambient size, and whether it is a quaternion (PlusJacobian).
  std::array<int8_t, kMaxBlocks> column{};
  std::array<int8_t, kMaxBlocks> size{};
  std::array<bool, kMaxBlocks> quaternion{};
  int8_t num_parameters = 0;
  int8_t row = 0;  // first row within the group
  int8_t num_residuals = 0;
};

class ElementBlockSystem : public SquareNewtonSystem {
 public:
  ElementBlockSystem(const AircraftModel& model, Trajectory* trajectory,
                     int num_threads)
      : model_(model),
        trajectory_(trajectory),
        n_(trajectory->num_elements()),
        num_threads_(num_threads) {}

  // Classifies the problem's residual blocks into groups; false with
  // *reason where the problem does not fit (src/solvers/
  // element_block_setup.cc).
  bool Init(const PeriodicStructure& structure, std::string* reason);

  std::string name() const override { return "newton_block"; }
  int size() const override { return kGroupRows * n_; }
  bool Evaluate(bool linearize, double* residuals) override;
  bool Solve(double* b, std::string* error) override;
  void Save() override;
  bool Update(const double* dx, double alpha) override;
  void Restore() override;

 private:
  // Init's steps. Where each parameter block sits: (kind, index), found
  // from its address in the trajectory's arrays (no hashing: this set-up ran
  // at 16 % of a solve at n = 10001 with hash maps).
  enum Kind { kElement, kAttitude, kMomenta, kPosition, kNone };
  struct Where {
    Kind kind;
    int index;
  };
  using GroupedIds = std::vector<std::pair<ceres::ResidualBlockId, int>>;
  Where Locate(const double* block) const;
  // The column of a block in group i (-1: held; -2: not in the group).
  int ColumnIn(int i, const Where& w) const;
  // A ceres::Problem's parameter blocks are the grid's, with the layout of
  // a periodic problem (x_0 held, the attitudes on the quaternion manifold);
  // sets quaternion_manifold_.
  bool CheckProblemBlocks(ceres::Problem* problem, std::string* reason);
  // The term of residual block `id` in group i (view: the lookup's
  // scratch); false where it has a block outside the group.
  bool MakeTerm(int i, const ResidualLookup& lookup, ceres::ResidualBlockId id,
                ResidualBlockView* view, Term* term) const;
  // The constraints' residual blocks, each with its group (the element's,
  // else the node's), in the order added; *count: the terms per group.
  bool GroupConstraints(const PeriodicStructure& s,
                        const ResidualLookup& lookup, GroupedIds* constraints,
                        std::vector<int>* count, std::string* reason) const;
  // terms_ and group_begin_, written in place: group i's four element
  // equations, then its constraints (no lists to merge: the set-up's memory
  // is fresh pages, which cost more than the work on them).
  bool FillTerms(const PeriodicStructure& s, const ResidualLookup& lookup,
                 const GroupedIds& constraints, std::vector<int> count,
                 std::string* reason);
  // Each term's first row: exactly 25 per group, the element equations 21.
  bool AssignRows(std::string* reason);

  // Group i's residuals into residuals[25 i ..]; with g, also its 25 x 38
  // block (Jacobian columns; the right-hand side column is left alone).
  bool EvaluateGroup(int i, double* residuals, double* g, double* scratch);
  // The forward elimination of group i's block g (right-hand side -r
  // already in it) into its factor rows; false with factor_error_ set.
  bool Factor(int i, double* g);
  // Group i's node map (12 x 25: z_i = m - Z1 z_{i+1} - Z0 z_0, row-major
  // [Z1 | Z0 | m]) and element map (13 x 25: e_i = m - A z_i - B z_{i+1},
  // [A | B | m]); the node map of group 0 is unused (z_0 is the closing
  // block's).
  double* NodeMap(int i) { return factors_.data() + i * kFactorSize; }
  double* ElementMap(int i) { return NodeMap(i) + kNodeMapSize; }
  // dst[0..count) := src[0..count) (dst 16-byte aligned, count even).
  void StoreRows(const double* src, int count, double* dst) const {
#if defined(__SSE2__)
    if (stream_) {
      for (int k = 0; k < count; k += 2) {
        _mm_stream_pd(dst + k, _mm_loadu_pd(src + k));
      }
      return;
    }
#endif
    std::copy(src, src + count, dst);
  }

  // Per group the two maps of the back substitution, solved for while the
  // pivot rows are in cache (5 kB per element: the pivot rows themselves,
  // kept before, were 7.5 kB, and their triangles were solved again in
  // every back substitution).
  static constexpr int kMapWidth = 2 * kNodeSize + 1;
  static constexpr int kNodeMapSize = kNodeSize * kMapWidth;        // 300
  static constexpr int kElementMapSize = kElementSize * kMapWidth;  // 325
  static constexpr int kFactorSize = kNodeMapSize + kElementMapSize + 1;
  static_assert(kFactorSize % 2 == 0 && kNodeMapSize % 2 == 0,
                "StoreRows streams pairs of doubles to 16-byte boundaries");
  static_assert(C::kNextNode == C::kNode + kNodeSize &&
                    kRhs == C::kNextNode + kNodeSize,
                "the element map's columns are contiguous in a group block");
  static constexpr size_t kStreamAboveBytes = size_t{32} << 20;

  const AircraftModel& model_;
  Trajectory* trajectory_;
  const int n_;
  const int num_threads_;
  const ceres::Manifold* quaternion_manifold_ = nullptr;
  ceres::QuaternionManifold own_quaternion_;  // a listed problem's
  std::vector<Term> terms_;                   // by group, in row order
  std::vector<int> group_begin_;              // n + 1 offsets into terms_
  LargeBuffer factors_;                       // n groups of kFactorSize
  // The cycle's carried rows during the forward pass, [z_i | - | z_0 | rhs].
  std::array<double, kNodeSize * kChainWidth> carried_{};
  Eigen::PartialPivLU<Eigen::Matrix<double, kNodeSize, kNodeSize>> closing_;
  Eigen::Matrix<double, kNodeSize, 1> closing_rhs_;
  std::vector<double> folded_;  // the -r folded into the factorization
  std::string factor_error_;    // a singular pivot found by Evaluate
  bool stream_ = false;         // StoreRows past the cache
  std::vector<double> dz_;      // node steps, n x 12
  std::vector<double> saved_;
};

}  // namespace internal
}  // namespace ifd

#endif  // IFD_SOLVERS_ELEMENT_BLOCK_SYSTEM_H_
