// The rows of C split by density: dense rows packed in a matrix, sparse rows in a flat list.
#include "passid/qp/row_store.hpp"

#include <cmath>

namespace passid::qp {

void RowStore::resize(int rows, int n) {
  rows_ = rows;
  n_ = n;
  const Eigen::Index cap = static_cast<Eigen::Index>(rows) * n;
  slot_.resize(rows);
  dense_.resize(rows, n);
  dense_rows_.resize(rows);
  sparse_list_.resize(rows);
  start_.resize(rows);
  len_.resize(rows);
  ent_row_.resize(cap);
  ent_col_.resize(cap);
  ent_val_.resize(cap);
  nnz_.resize(rows);
  count_.resize(rows);
  norm_.resize(rows);
  dense_out_.resize(rows);
  row_.resize(n);
  pattern_valid_ = false;
  dense_count_ = sparse_rows_ = entries_ = 0;
}

bool RowStore::patternUnchanged(const Eigen::MatrixXd& C) const {
  if (!pattern_valid_) return false;
  for (int i = 0; i < rows_; ++i)
    if (count_[i] != nnz_[i]) return false;
  // Same counts and every stored position still nonzero: the same pattern.
  for (int e = 0; e < entries_; ++e)
    if (C(ent_row_[e], ent_col_[e]) == 0.0) return false;
  return true;
}

void RowStore::buildPattern(const Eigen::MatrixXd& C) {
  dense_count_ = sparse_rows_ = entries_ = 0;
  for (int i = 0; i < rows_; ++i) {
    nnz_[i] = count_[i];
    if (4 * nnz_[i] > n_) {
      dense_rows_[dense_count_] = i;
      slot_[i] = dense_count_++;
      continue;
    }
    slot_[i] = -1;
    sparse_list_[sparse_rows_++] = i;
    start_[i] = entries_;
    len_[i] = nnz_[i];
    for (int j = 0; j < n_; ++j)
      if (C(i, j) != 0.0) {
        ent_row_[entries_] = i;
        ent_col_[entries_++] = j;
      }
  }
  pattern_valid_ = true;
}

void RowStore::load(const Eigen::MatrixXd& C) {
  // Vectorised column-wise pass: nonzeros and squared norms per row.
  auto count = count_.head(rows_).array();
  auto norm = norm_.head(rows_).array();
  count.setZero();
  norm.setZero();
  for (int j = 0; j < n_; ++j) {
    count += (C.col(j).array() != 0.0).cast<int>();
    norm += C.col(j).array().square();
  }
  norm = norm.sqrt();
  if (!patternUnchanged(C)) buildPattern(C);
  for (int e = 0; e < entries_; ++e) ent_val_[e] = C(ent_row_[e], ent_col_[e]);
  for (int r = 0; r < dense_count_; ++r) dense_.row(r) = C.row(dense_rows_[r]);
}

void RowStore::multiplyDense(const Eigen::VectorXd& x, Eigen::VectorXd& out) {
  if (dense_count_ > 0) {
    auto d = dense_out_.head(dense_count_);
    d.noalias() = dense_.topRows(dense_count_) * x;
    for (int r = 0; r < dense_count_; ++r) out[dense_rows_[r]] = d[r];
  }
}

void RowStore::multiplySparse(const Eigen::VectorXd& x, Eigen::VectorXd& out) {
  // A row's entries are contiguous: sum them in a register (the rows are independent chains)
  // rather than through out[] (a store-to-load dependency per entry).
  const int* col = ent_col_.data();
  const double* val = ent_val_.data();
  for (int s = 0; s < sparse_rows_; ++s) {
    const int i = sparse_list_[s];
    double acc = 0.0;
    for (int e = start_[i], end = start_[i] + len_[i]; e < end; ++e) acc += val[e] * x[col[e]];
    out[i] = acc;
  }
}

double RowStore::dot(int i, const Eigen::VectorXd& x) const {
  if (slot_[i] >= 0) return dense_.row(slot_[i]).dot(x.transpose());
  double s = 0.0;
  for (int e = start_[i]; e < start_[i] + len_[i]; ++e) s += ent_val_[e] * x[ent_col_[e]];
  return s;
}

void RowStore::reduce(int i, EqualityReduction& eq, Eigen::Ref<Eigen::VectorXd> out) {
  if (slot_[i] >= 0) {
    row_ = dense_.row(slot_[i]).transpose();
    eq.reduceNormal(row_, out);
    return;
  }
  eq.reduceSparse(ent_col_.data() + start_[i], ent_val_.data() + start_[i], len_[i], out);
}

}  // namespace passid::qp
