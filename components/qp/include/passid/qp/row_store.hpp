// The rows of C split by density: dense rows packed in a matrix, sparse rows in a flat list.
#pragma once

#include <Eigen/Core>

#include "passid/qp/equality_reduction.hpp"

namespace passid::qp {

// Control QPs mix dense rows (torque limits, passivity) with very sparse ones (friction cones,
// bounds written as rows); the per-iteration product C x and the reduced normals then cost
// nnz instead of rows * n. load() scans C once per solve (also giving the row norms); the
// sparsity pattern is kept from the previous load() when it is unchanged.
class RowStore {
 public:
  void resize(int rows, int n);
  void load(const Eigen::MatrixXd& C);

  double norm(int i) const { return norm_[i]; }
  // out = C x.
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& out) {
    multiplySparse(x, out);
    multiplyDense(x, out);
  }
  // The sparse rows / the packed dense rows of out = C x only.
  void multiplySparse(const Eigen::VectorXd& x, Eigen::VectorXd& out);
  void multiplyDense(const Eigen::VectorXd& x, Eigen::VectorXd& out);
  bool isDense(int i) const { return slot_[i] >= 0; }
  int denseCount() const { return dense_count_; }
  const int* denseRows() const { return dense_rows_.data(); }
  int sparseCount() const { return sparse_rows_; }
  const int* sparseRows() const { return sparse_list_.data(); }
  // c_i^T x.
  double dot(int i, const Eigen::VectorXd& x) const;
  // Sparse row i: its columns (len entries); nullptr for a packed dense row.
  const int* sparseColumns(int i, int& len) const {
    if (slot_[i] >= 0) return nullptr;
    len = len_[i];
    return ent_col_.data() + start_[i];
  }
  // Reduced normal Z^T c_i through the equality reduction.
  void reduce(int i, EqualityReduction& eq, Eigen::Ref<Eigen::VectorXd> out);

 private:
  bool patternUnchanged(const Eigen::MatrixXd& C) const;
  void buildPattern(const Eigen::MatrixXd& C);

  int rows_ = 0, n_ = 0, dense_count_ = 0, sparse_rows_ = 0, entries_ = 0;
  bool pattern_valid_ = false;
  Eigen::VectorXi slot_;         // >= 0: row of dense_; < 0: sparse
  Eigen::MatrixXd dense_;        // dense rows, packed
  Eigen::VectorXi dense_rows_;   // original index of each packed dense row
  Eigen::VectorXi sparse_list_;  // original index of each sparse row
  Eigen::VectorXi start_, len_;  // per row: its entries in the flat list
  Eigen::VectorXi ent_row_, ent_col_;
  Eigen::VectorXd ent_val_;
  Eigen::VectorXi nnz_, count_;  // nonzeros per row: stored pattern / current C
  Eigen::VectorXd norm_, dense_out_, row_;
};

}  // namespace passid::qp
