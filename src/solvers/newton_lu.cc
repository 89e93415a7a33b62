#include "ifd/solvers/newton_lu.h"

#include <suitesparse/klu.h>
#include <suitesparse/umfpack.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numeric>
#include <thread>
#include <unordered_map>
#include <vector>

#include "ceres/cost_function.h"
#include "ceres/manifold.h"
#include "glog/logging.h"
#include "ifd/core/stopwatch.h"

namespace ifd {
namespace {

// The square system r(x) = 0 of a ceres::Problem, its Jacobian in the
// tangent spaces in a fixed CSR pattern (rows: residuals in residual block
// order; columns: tangent coordinates of the variable parameter blocks in
// the problem's order), and the manifold update.
class SquareSystem {
 public:
  // Returns false with *error if the problem is not square.
  bool Init(ceres::Problem* problem, std::string* error);

  int size() const { return num_rows_; }
  const std::vector<int>& row_start() const { return row_start_; }
  const std::vector<int>& columns() const { return columns_; }
  std::vector<double>& values() { return values_; }

  // r(x) and, if with_jacobian, J(x) into values(). False if a residual
  // block cannot be evaluated.
  bool Evaluate(bool with_jacobian, int num_threads, double* residuals);
  // x := Plus(x0, alpha dx) for every variable block (x0 from Save).
  void Save();
  bool Update(const double* dx, double alpha);
  void Restore();

 private:
  struct Block {
    double* values;
    int size;
    int tangent_size;
    int column;  // first tangent column
    const ceres::Manifold* manifold;
    std::vector<double> plus_jacobian;  // size x tangent_size, row-major
  };
  struct Residual {
    const ceres::CostFunction* cost;
    std::vector<double*> parameters;
    std::vector<int> block;       // index into blocks_, -1 if constant
    std::vector<int> row_offset;  // per parameter: offset within a row
    int row = 0;                  // first row
  };
  std::vector<Block> blocks_;
  std::vector<Residual> residuals_;
  std::vector<double> saved_;  // values of all variable blocks
  int num_rows_ = 0;
  int num_columns_ = 0;
  int max_residuals_ = 0;
  int max_block_size_ = 0;
  std::vector<int> row_start_;
  std::vector<int> columns_;
  std::vector<double> values_;
};

bool SquareSystem::Init(ceres::Problem* problem, std::string* error) {
  std::vector<double*> parameter_blocks;
  problem->GetParameterBlocks(&parameter_blocks);
  std::unordered_map<const double*, int> index;
  for (double* values : parameter_blocks) {
    if (problem->IsParameterBlockConstant(values)) continue;
    Block b;
    b.values = values;
    b.size = problem->ParameterBlockSize(values);
    b.tangent_size = problem->ParameterBlockTangentSize(values);
    b.column = num_columns_;
    b.manifold = problem->GetManifold(values);
    if (b.manifold != nullptr) {
      b.plus_jacobian.resize(b.size * b.tangent_size);
    }
    num_columns_ += b.tangent_size;
    max_block_size_ = std::max(max_block_size_, b.size);
    index[values] = static_cast<int>(blocks_.size());
    blocks_.push_back(std::move(b));
  }
  std::vector<ceres::ResidualBlockId> ids;
  problem->GetResidualBlocks(&ids);
  residuals_.resize(ids.size());
  for (size_t k = 0; k < ids.size(); ++k) {
    Residual& r = residuals_[k];
    r.cost = problem->GetCostFunctionForResidualBlock(ids[k]);
    problem->GetParameterBlocksForResidualBlock(ids[k], &r.parameters);
    r.row = num_rows_;
    num_rows_ += r.cost->num_residuals();
    max_residuals_ = std::max(max_residuals_, r.cost->num_residuals());
    for (double* p : r.parameters) {
      const auto it = index.find(p);
      r.block.push_back(it == index.end() ? -1 : it->second);
    }
  }
  if (num_rows_ != num_columns_) {
    *error = "newton_lu: the problem is not square (" +
             std::to_string(num_rows_) + " residuals, " +
             std::to_string(num_columns_) + " tangent-space unknowns)";
    return false;
  }
  // CSR pattern: in every row of a residual block, the columns of its
  // variable blocks in increasing order (blocks own disjoint column ranges).
  row_start_.assign(num_rows_ + 1, 0);
  for (Residual& r : residuals_) {
    std::vector<int> order;
    for (size_t j = 0; j < r.parameters.size(); ++j) {
      if (r.block[j] >= 0) order.push_back(static_cast<int>(j));
    }
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return blocks_[r.block[a]].column < blocks_[r.block[b]].column;
    });
    r.row_offset.assign(r.parameters.size(), -1);
    int width = 0;
    for (int j : order) {
      r.row_offset[j] = width;
      width += blocks_[r.block[j]].tangent_size;
    }
    for (int i = 0; i < r.cost->num_residuals(); ++i) {
      row_start_[r.row + i + 1] = width;
    }
  }
  std::partial_sum(row_start_.begin(), row_start_.end(), row_start_.begin());
  columns_.resize(row_start_.back());
  values_.assign(row_start_.back(), 0.0);
  for (const Residual& r : residuals_) {
    for (int i = 0; i < r.cost->num_residuals(); ++i) {
      for (size_t j = 0; j < r.parameters.size(); ++j) {
        if (r.block[j] < 0) continue;
        const Block& b = blocks_[r.block[j]];
        for (int c = 0; c < b.tangent_size; ++c) {
          columns_[row_start_[r.row + i] + r.row_offset[j] + c] = b.column + c;
        }
      }
    }
  }
  return true;
}

bool SquareSystem::Evaluate(bool with_jacobian, int num_threads,
                            double* residuals) {
  if (with_jacobian) {
    ParallelChunks(static_cast<int>(blocks_.size()), num_threads,
                   [&](int begin, int end, int) {
                     for (int k = begin; k < end; ++k) {
                       Block& b = blocks_[k];
                       if (b.manifold != nullptr) {
                         b.manifold->PlusJacobian(b.values,
                                                  b.plus_jacobian.data());
                       }
                     }
                   });
  }
  std::vector<char> ok(std::max(1, num_threads), 1);
  ParallelChunks(
      static_cast<int>(residuals_.size()), num_threads,
      [&](int begin, int end, int thread) {
        std::vector<std::vector<double>> ambient;
        std::vector<double*> jacobians;
        for (int k = begin; k < end; ++k) {
          const Residual& r = residuals_[k];
          const int m = r.cost->num_residuals();
          const size_t np = r.parameters.size();
          if (with_jacobian) {
            ambient.resize(std::max(ambient.size(), np));
            jacobians.assign(np, nullptr);
            for (size_t j = 0; j < np; ++j) {
              if (r.block[j] < 0) continue;
              ambient[j].resize(m * blocks_[r.block[j]].size);
              jacobians[j] = ambient[j].data();
            }
          }
          if (!r.cost->Evaluate(r.parameters.data(), residuals + r.row,
                                with_jacobian ? jacobians.data() : nullptr)) {
            ok[thread] = 0;
            return;
          }
          if (!with_jacobian) continue;
          for (size_t j = 0; j < np; ++j) {
            if (r.block[j] < 0) continue;
            const Block& b = blocks_[r.block[j]];
            const double* a = ambient[j].data();  // m x size
            for (int i = 0; i < m; ++i) {
              double* out =
                  values_.data() + row_start_[r.row + i] + r.row_offset[j];
              const double* a_row = a + i * b.size;
              if (b.manifold == nullptr) {
                std::copy(a_row, a_row + b.size, out);
                continue;
              }
              // (m x size) (size x tangent): one row.
              const double* p = b.plus_jacobian.data();
              for (int c = 0; c < b.tangent_size; ++c) {
                double sum = 0.0;
                for (int s = 0; s < b.size; ++s) {
                  sum += a_row[s] * p[s * b.tangent_size + c];
                }
                out[c] = sum;
              }
            }
          }
        }
      });
  return std::all_of(ok.begin(), ok.end(), [](char c) { return c != 0; });
}

void SquareSystem::Save() {
  saved_.clear();
  for (const Block& b : blocks_) {
    saved_.insert(saved_.end(), b.values, b.values + b.size);
  }
}

void SquareSystem::Restore() {
  size_t offset = 0;
  for (Block& b : blocks_) {
    std::copy(saved_.begin() + offset, saved_.begin() + offset + b.size,
              b.values);
    offset += b.size;
  }
}

bool SquareSystem::Update(const double* dx, double alpha) {
  size_t offset = 0;
  std::vector<double> delta(max_block_size_);
  for (Block& b : blocks_) {
    const double* x0 = saved_.data() + offset;
    for (int c = 0; c < b.tangent_size; ++c) {
      delta[c] = alpha * dx[b.column + c];
    }
    if (b.manifold != nullptr) {
      if (!b.manifold->Plus(x0, delta.data(), b.values)) return false;
    } else {
      for (int c = 0; c < b.size; ++c) b.values[c] = x0[c] + delta[c];
    }
    offset += b.size;
  }
  return true;
}

// A sparse LU of the square Jacobian. The CSR arrays of J are the CSC
// arrays of J^T, so the factorization is of A = J^T and the Newton
// system J dx = b is solved as A^T dx = b.
class SparseLuSolver {
 public:
  virtual ~SparseLuSolver() = default;
  // Symbolic analysis of the pattern (once).
  virtual bool Analyze(int n, const int* ap, const int* ai,
                       std::string* error) = 0;
  // Numeric factorization of the current values, then b := J^{-1} b.
  virtual bool FactorAndSolve(const double* ax, double* b,
                              std::string* error) = 0;
};

class KluSolver : public SparseLuSolver {
 public:
  KluSolver() {
    klu_defaults(&common_);
    // The diagonal of J pairs residual i with unknown i, which means
    // nothing here: a symmetric (AMD) ordering of J + J^T then meets
    // off-diagonal pivots and fills in (34 s per factorization at n = 1001
    // measured). COLAMD orders the columns for any row pivoting.
    common_.ordering = 1;
  }
  ~KluSolver() override {
    if (numeric_ != nullptr) klu_free_numeric(&numeric_, &common_);
    if (symbolic_ != nullptr) klu_free_symbolic(&symbolic_, &common_);
  }
  bool Analyze(int n, const int* ap, const int* ai,
               std::string* error) override {
    n_ = n;
    ap_ = ap;
    ai_ = ai;
    symbolic_ =
        klu_analyze(n, const_cast<int*>(ap), const_cast<int*>(ai), &common_);
    if (symbolic_ == nullptr) {
      *error = "KLU symbolic analysis failed (status " +
               std::to_string(common_.status) + ")";
      return false;
    }
    return true;
  }
  bool FactorAndSolve(const double* ax, double* b,
                      std::string* error) override {
    double* x = const_cast<double*>(ax);
    int* ap = const_cast<int*>(ap_);
    int* ai = const_cast<int*>(ai_);
    bool factored = false;
    if (numeric_ != nullptr) {
      // Refactor with the previous pivot sequence; keep it if the pivots
      // have not degraded (reciprocal pivot growth), else pivot afresh.
      if (klu_refactor(ap, ai, x, symbolic_, numeric_, &common_) &&
          klu_rgrowth(ap, ai, x, symbolic_, numeric_, &common_) &&
          common_.rgrowth > 1e-3 * first_rgrowth_) {
        factored = true;
      } else {
        klu_free_numeric(&numeric_, &common_);
      }
    }
    if (!factored) {
      numeric_ = klu_factor(ap, ai, x, symbolic_, &common_);
      if (numeric_ == nullptr) {
        *error = "KLU factorization failed (status " +
                 std::to_string(common_.status) + ": singular Jacobian?)";
        return false;
      }
      klu_rgrowth(ap, ai, x, symbolic_, numeric_, &common_);
      first_rgrowth_ = common_.rgrowth;
    }
    if (!klu_tsolve(symbolic_, numeric_, n_, 1, b, &common_)) {
      *error = "KLU solve failed";
      return false;
    }
    return true;
  }

 private:
  klu_common common_;
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
  int n_ = 0;
  const int* ap_ = nullptr;
  const int* ai_ = nullptr;
  double first_rgrowth_ = 0;
};

class UmfpackSolver : public SparseLuSolver {
 public:
  UmfpackSolver() { umfpack_di_defaults(control_); }
  ~UmfpackSolver() override {
    if (numeric_ != nullptr) umfpack_di_free_numeric(&numeric_);
    if (symbolic_ != nullptr) umfpack_di_free_symbolic(&symbolic_);
  }
  bool Analyze(int n, const int* ap, const int* ai,
               std::string* error) override {
    n_ = n;
    ap_ = ap;
    ai_ = ai;
    const int status =
        umfpack_di_symbolic(n, n, ap, ai, nullptr, &symbolic_, control_, info_);
    if (status != UMFPACK_OK) {
      *error = "UMFPACK symbolic analysis failed (status " +
               std::to_string(status) + ")";
      return false;
    }
    return true;
  }
  bool FactorAndSolve(const double* ax, double* b,
                      std::string* error) override {
    if (numeric_ != nullptr) umfpack_di_free_numeric(&numeric_);
    int status =
        umfpack_di_numeric(ap_, ai_, ax, symbolic_, &numeric_, control_, info_);
    if (status != UMFPACK_OK) {
      *error = "UMFPACK factorization failed (status " +
               std::to_string(status) + ": singular Jacobian?)";
      return false;
    }
    x_.resize(n_);
    status = umfpack_di_solve(UMFPACK_At, ap_, ai_, ax, x_.data(), b, numeric_,
                              control_, info_);
    if (status != UMFPACK_OK) {
      *error = "UMFPACK solve failed (status " + std::to_string(status) + ")";
      return false;
    }
    std::copy(x_.begin(), x_.end(), b);
    return true;
  }

 private:
  double control_[UMFPACK_CONTROL];
  double info_[UMFPACK_INFO];
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  int n_ = 0;
  const int* ap_ = nullptr;
  const int* ai_ = nullptr;
  std::vector<double> x_;
};

// The generic square system with its sparse LU, as the Newton loop sees it.
class SparseLuSystem : public SquareNewtonSystem {
 public:
  SparseLuSystem(SquareSystem* system, SparseLuSolver* lu, int num_threads)
      : system_(system), lu_(lu), num_threads_(num_threads) {}
  std::string name() const override { return "newton_lu"; }
  int size() const override { return system_->size(); }
  bool Evaluate(bool linearize, double* residuals) override {
    return system_->Evaluate(linearize, num_threads_, residuals);
  }
  bool Solve(double* b, std::string* error) override {
    return lu_->FactorAndSolve(system_->values().data(), b, error);
  }
  void Save() override { system_->Save(); }
  bool Update(const double* dx, double alpha) override {
    return system_->Update(dx, alpha);
  }
  void Restore() override { system_->Restore(); }

 private:
  SquareSystem* system_;
  SparseLuSolver* lu_;
  int num_threads_;
};

}  // namespace

bool SolveNewtonLu(const NewtonLuOptions& options, ceres::Problem* problem,
                   ResidualMaxNormMonitor* monitor,
                   ceres::Solver::Summary* summary) {
  const auto start = Now();
  *summary = ceres::Solver::Summary();
  summary->termination_type = ceres::FAILURE;
  SquareSystem system;
  std::string error;
  if (!system.Init(problem, &error)) {
    summary->message = error;
    return false;
  }
  const int n = system.size();
  std::unique_ptr<SparseLuSolver> lu;
  if (options.library == SparseLu::kUmfpack) {
    lu.reset(new UmfpackSolver);
  } else {
    lu.reset(new KluSolver);
  }
  if (!lu->Analyze(n, system.row_start().data(), system.columns().data(),
                   &error)) {
    summary->message = "newton_lu: " + error;
    return false;
  }
  SparseLuSystem square(&system, lu.get(), options.num_threads);
  SolveSquareNewton(options, &square, monitor, start, summary);
  return true;
}

bool ParseSparseLu(const std::string& name, SparseLu* library,
                   std::string* error) {
  if (name == "klu") {
    *library = SparseLu::kKlu;
  } else if (name == "umfpack") {
    *library = SparseLu::kUmfpack;
  } else {
    *error = "--sparse_lu=" + name + ": unknown library (use klu or umfpack)";
    return false;
  }
  return true;
}

}  // namespace ifd
