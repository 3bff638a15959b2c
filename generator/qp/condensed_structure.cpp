#include "qp/condensed_structure.hpp"

#include <algorithm>
#include <tuple>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>

namespace trajgen {
namespace {

// Eigen's AMD on a symmetric pattern given as (row, col) pairs of the upper triangle.
std::vector<int> amd_order(int dim, const std::vector<std::pair<int, int>>& upper) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(2 * upper.size());
  for (const auto& [i, j] : upper) {
    t.emplace_back(i, j, 1.0);
    if (i != j) t.emplace_back(j, i, 1.0);
  }
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> full(dim, dim);
  full.setFromTriplets(t.begin(), t.end());
  Eigen::AMDOrdering<int> amd;
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order;
  amd(full, order);
  std::vector<int> perm(dim);
  for (int k = 0; k < dim; ++k) perm[k] = order.indices()[k];
  return perm;
}

}  // namespace

CondensedStructure build_condensed_structure(const QpPattern& qp, KktOrdering ordering, int max_row_nnz) {
  const int n = qp.n, np = qp.n + qp.p;
  CondensedStructure c;
  // G by rows (columns ascending within a row).
  std::vector<std::vector<std::pair<int, int>>> rows(qp.m);  // (column, value index)
  for (int j = 0; j < n; ++j)
    for (int k = qp.G.colptr[j]; k < qp.G.colptr[j + 1]; ++k) rows[qp.G.rowind[k]].emplace_back(j, k);
  std::vector<int> kept_rows;
  c.g_ptr.assign(1, 0);
  for (int i = 0; i < qp.m; ++i) {
    const auto& row = rows[i];
    if (static_cast<long long>(row.size()) > max_row_nnz) {
      kept_rows.push_back(i);
      continue;
    }
    c.elim_rows.push_back(i);
    for (const auto& [col, k] : row) {
      c.g_val.push_back(k);
      c.g_col.push_back(col);
    }
    c.g_ptr.push_back(static_cast<int>(c.g_val.size()));
    const long long r = static_cast<long long>(row.size());
    c.assembly_flops += 1 + r + r * (r + 1);  // W_i, W_i g_a, multiply-adds
  }
  const int dim = np + static_cast<int>(kept_rows.size());
  // Full KKT index of each condensed index (x, y, then the kept rows).
  std::vector<int> full_index(dim);
  for (int i = 0; i < np; ++i) full_index[i] = i;
  for (size_t t = 0; t < kept_rows.size(); ++t) full_index[np + t] = np + kept_rows[t];

  // Entries of the condensed upper triangle in condensed order, tagged with their source.
  enum Kind { kDiag, kP, kA, kG, kPair };
  std::vector<std::tuple<int, int, int, int>> src;  // row, col, kind, index
  for (int i = 0; i < dim; ++i) src.emplace_back(i, i, kDiag, i);
  for (int j = 0; j < n; ++j) {
    for (int k = qp.P.colptr[j]; k < qp.P.colptr[j + 1]; ++k) src.emplace_back(qp.P.rowind[k], j, kP, k);
    for (int k = qp.A.colptr[j]; k < qp.A.colptr[j + 1]; ++k) src.emplace_back(j, n + qp.A.rowind[k], kA, k);
  }
  for (size_t t = 0; t < kept_rows.size(); ++t)
    for (const auto& [col, k] : rows[kept_rows[t]]) src.emplace_back(col, np + static_cast<int>(t), kG, k);
  int pair = 0;
  for (int i : c.elim_rows) {
    const auto& row = rows[i];
    for (size_t a = 0; a < row.size(); ++a)
      for (size_t b = a; b < row.size(); ++b) src.emplace_back(row[a].first, row[b].first, kPair, pair++);
  }

  std::vector<int> perm(dim);
  for (int k = 0; k < dim; ++k) perm[k] = k;
  if (ordering == KktOrdering::amd) {
    std::vector<std::pair<int, int>> upper;
    upper.reserve(src.size());
    for (const auto& e : src) upper.emplace_back(std::get<0>(e), std::get<1>(e));
    perm = amd_order(dim, upper);
  }

  KktStructure& kkt = c.kkt;
  kkt.dim = dim;
  kkt.pinv.assign(dim, -1);
  for (int k = 0; k < dim; ++k) kkt.pinv[perm[k]] = k;
  kkt.perm.resize(dim);
  for (int k = 0; k < dim; ++k) kkt.perm[k] = full_index[perm[k]];
  std::vector<std::tuple<int, int, int, int>> entries;  // permuted col, row, kind, index
  entries.reserve(src.size());
  for (const auto& [i, j, kind, index] : src) {
    const int a = kkt.pinv[i], b = kkt.pinv[j];
    entries.emplace_back(std::max(a, b), std::min(a, b), kind, index);
  }
  std::sort(entries.begin(), entries.end());  // the diagonal (row == col) ends each column
  kkt.colptr.assign(dim + 1, 0);
  kkt.P_to_kkt.assign(qp.P.nnz(), -1);
  kkt.A_to_kkt.assign(qp.A.nnz(), -1);
  kkt.G_to_kkt.assign(qp.G.nnz(), -1);
  c.pair_pos.assign(pair, -1);
  int last_col = -1, last_row = -1;
  for (const auto& [col, row, kind, index] : entries) {
    if (col != last_col || row != last_row) {
      kkt.rowind.push_back(row);
      kkt.colptr[col + 1]++;
      last_col = col;
      last_row = row;
    }
    const int pos = static_cast<int>(kkt.rowind.size()) - 1;
    if (kind == kP) kkt.P_to_kkt[index] = pos;
    if (kind == kA) kkt.A_to_kkt[index] = pos;
    if (kind == kG) kkt.G_to_kkt[index] = pos;
    if (kind == kPair) c.pair_pos[index] = pos;
  }
  for (int j = 0; j < dim; ++j) kkt.colptr[j + 1] += kkt.colptr[j];
  return c;
}

}  // namespace trajgen
