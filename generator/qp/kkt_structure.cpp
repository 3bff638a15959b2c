#include "qp/kkt_structure.hpp"

#include <algorithm>
#include <tuple>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>
#include <fmt/format.h>
#include "common/input_error.hpp"

namespace trajgen {
namespace {

void validate_csc(const CscPattern& c, int rows, int cols, const char* name, bool upper) {
  auto fail = [&](const std::string& why) { throw InputError(fmt::format("{}: {}", name, why)); };
  if (c.rows != rows || c.cols != cols)
    fail(fmt::format("is {}x{}, expected {}x{}", c.rows, c.cols, rows, cols));
  if (static_cast<int>(c.colptr.size()) != cols + 1)
    fail(fmt::format("colptr has {} entries, expected {}", c.colptr.size(), cols + 1));
  if (c.colptr[0] != 0) fail("colptr[0] must be 0");
  for (int j = 0; j < cols; ++j)
    if (c.colptr[j + 1] < c.colptr[j]) fail(fmt::format("colptr decreases at column {}", j));
  if (static_cast<int>(c.rowind.size()) != c.colptr[cols])
    fail(fmt::format("rowind has {} entries, colptr says {}", c.rowind.size(), c.colptr[cols]));
  for (int j = 0; j < cols; ++j)
    for (int k = c.colptr[j]; k < c.colptr[j + 1]; ++k) {
      int r = c.rowind[k];
      if (r < 0 || r >= rows) fail(fmt::format("row index {} out of range in column {}", r, j));
      if (k > c.colptr[j] && r <= c.rowind[k - 1])
        fail(fmt::format("row indices not sorted and unique in column {}", j));
      if (upper && r > j) fail(fmt::format("entry ({},{}) below the diagonal; give the upper triangle", r, j));
    }
}

}  // namespace

void validate_pattern(const QpPattern& qp) {
  if (qp.n < 1) throw InputError(fmt::format("n: must be at least 1, got {}", qp.n));
  if (qp.p < 0) throw InputError(fmt::format("p: must be non-negative, got {}", qp.p));
  if (qp.m < 0) throw InputError(fmt::format("m: must be non-negative, got {}", qp.m));
  validate_csc(qp.P, qp.n, qp.n, "P", true);
  validate_csc(qp.A, qp.p, qp.n, "A", false);
  validate_csc(qp.G, qp.m, qp.n, "G", false);
}

std::string ordering_name(KktOrdering ordering) {
  return ordering == KktOrdering::amd ? "amd" : "natural";
}

void kkt_upper_pattern(const QpPattern& qp, std::vector<int>& colptr, std::vector<int>& rowind) {
  const int n = qp.n, p = qp.p, dim = qp.n + qp.p + qp.m;
  std::vector<std::vector<int>> cols(dim);
  for (int j = 0; j < n; ++j) {
    for (int k = qp.P.colptr[j]; k < qp.P.colptr[j + 1]; ++k) cols[j].push_back(qp.P.rowind[k]);
    for (int k = qp.A.colptr[j]; k < qp.A.colptr[j + 1]; ++k) cols[n + qp.A.rowind[k]].push_back(j);
    for (int k = qp.G.colptr[j]; k < qp.G.colptr[j + 1]; ++k) cols[n + p + qp.G.rowind[k]].push_back(j);
  }
  colptr.assign(1, 0);
  rowind.clear();
  for (int j = 0; j < dim; ++j) {
    cols[j].push_back(j);
    std::sort(cols[j].begin(), cols[j].end());
    cols[j].erase(std::unique(cols[j].begin(), cols[j].end()), cols[j].end());
    rowind.insert(rowind.end(), cols[j].begin(), cols[j].end());
    colptr.push_back(static_cast<int>(rowind.size()));
  }
}

std::vector<int> kkt_ordering(const QpPattern& qp, KktOrdering ordering) {
  const int dim = qp.n + qp.p + qp.m;
  std::vector<int> perm(dim);
  for (int k = 0; k < dim; ++k) perm[k] = k;
  if (ordering == KktOrdering::natural) return perm;
  std::vector<int> colptr, rowind;
  kkt_upper_pattern(qp, colptr, rowind);
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < dim; ++j)
    for (int k = colptr[j]; k < colptr[j + 1]; ++k) {
      t.emplace_back(rowind[k], j, 1.0);
      if (rowind[k] != j) t.emplace_back(j, rowind[k], 1.0);
    }
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> full(dim, dim);
  full.setFromTriplets(t.begin(), t.end());
  Eigen::AMDOrdering<int> amd;
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order;
  amd(full, order);
  // Eigen returns the elimination order: indices()[k] = original index k-th.
  for (int k = 0; k < dim; ++k) perm[k] = order.indices()[k];
  return perm;
}

KktStructure build_kkt_structure(const QpPattern& qp, const std::vector<int>& perm) {
  const int n = qp.n, p = qp.p, dim = qp.n + qp.p + qp.m;
  KktStructure kkt;
  kkt.dim = dim;
  kkt.perm = perm;
  kkt.pinv.assign(dim, -1);
  for (int k = 0; k < dim; ++k) kkt.pinv[perm[k]] = k;
  // (column, row, source) with source = -1 for a diagonal, else a tagged value index.
  enum Kind { kDiag, kP, kA, kG };
  std::vector<std::tuple<int, int, int, int>> entries;  // col, row, kind, index
  auto add = [&](int i, int j, Kind kind, int index) {
    int a = kkt.pinv[i], b = kkt.pinv[j];
    entries.emplace_back(std::max(a, b), std::min(a, b), kind, index);
  };
  for (int i = 0; i < dim; ++i) add(i, i, kDiag, i);
  for (int j = 0; j < n; ++j) {
    for (int k = qp.P.colptr[j]; k < qp.P.colptr[j + 1]; ++k) add(qp.P.rowind[k], j, kP, k);
    for (int k = qp.A.colptr[j]; k < qp.A.colptr[j + 1]; ++k) add(n + qp.A.rowind[k], j, kA, k);
    for (int k = qp.G.colptr[j]; k < qp.G.colptr[j + 1]; ++k) add(n + p + qp.G.rowind[k], j, kG, k);
  }
  std::sort(entries.begin(), entries.end());
  kkt.colptr.assign(dim + 1, 0);
  kkt.P_to_kkt.assign(qp.P.nnz(), -1);
  kkt.A_to_kkt.assign(qp.A.nnz(), -1);
  kkt.G_to_kkt.assign(qp.G.nnz(), -1);
  int last_col = -1, last_row = -1;
  for (const auto& [col, row, kind, index] : entries) {
    if (col != last_col || row != last_row) {  // a P diagonal shares the diagonal's slot
      kkt.rowind.push_back(row);
      kkt.colptr[col + 1]++;
      last_col = col;
      last_row = row;
    }
    int pos = static_cast<int>(kkt.rowind.size()) - 1;
    if (kind == kP) kkt.P_to_kkt[index] = pos;
    if (kind == kA) kkt.A_to_kkt[index] = pos;
    if (kind == kG) kkt.G_to_kkt[index] = pos;
  }
  for (int j = 0; j < dim; ++j) kkt.colptr[j + 1] += kkt.colptr[j];
  return kkt;
}

SymbolicLdl symbolic_ldl(const KktStructure& kkt) {
  const int dim = kkt.dim;
  SymbolicLdl s;
  s.parent.assign(dim, -1);
  std::vector<int> ancestor(dim, -1);
  // Elimination tree (Liu), with path compression through `ancestor`.
  for (int k = 0; k < dim; ++k)
    for (int q = kkt.colptr[k]; q < kkt.colptr[k + 1]; ++q) {
      int i = kkt.rowind[q];
      while (i != -1 && i < k) {
        int next = ancestor[i];
        ancestor[i] = k;
        if (next == -1) s.parent[i] = k;
        i = next;
      }
    }
  // Row patterns: row k of L is the etree reach of column k's entries.
  std::vector<int> mark(dim, -1);
  std::vector<std::vector<int>> rows(dim);
  std::vector<int> col_count(dim, 0);
  for (int k = 0; k < dim; ++k) {
    mark[k] = k;
    for (int q = kkt.colptr[k]; q < kkt.colptr[k + 1]; ++q)
      for (int i = kkt.rowind[q]; i != -1 && mark[i] != k; i = s.parent[i]) {
        mark[i] = k;
        rows[k].push_back(i);
      }
    std::sort(rows[k].begin(), rows[k].end());
    for (int j : rows[k]) col_count[j]++;
  }
  s.L_colptr.assign(dim + 1, 0);
  for (int j = 0; j < dim; ++j) s.L_colptr[j + 1] = s.L_colptr[j] + col_count[j];
  s.L_rowind.assign(s.L_colptr[dim], -1);
  std::vector<int> fill(s.L_colptr.begin(), s.L_colptr.end() - 1);
  s.row_ptr.assign(1, 0);
  for (int k = 0; k < dim; ++k) {
    for (int j : rows[k]) {
      int pos = fill[j]++;
      s.L_rowind[pos] = k;
      s.row_col.push_back(j);
      s.row_pos.push_back(pos);
      s.factor_flops += (pos - s.L_colptr[j]) + 2;  // column update, L(k,j), d_k
    }
    s.factor_flops += 1;  // 1/d_k
    s.row_ptr.push_back(static_cast<int>(s.row_col.size()));
  }
  s.solve_flops = 2 * s.l_nnz() + dim;
  return s;
}

}  // namespace trajgen
