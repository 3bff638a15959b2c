// Structure of the reduced quasi-definite KKT matrix of a QP pattern, its
// fill-reducing ordering and the symbolic LDL' factor, all computed at
// generation time so that the emitted C only walks index tables.
//
//   K = [ P + reg I   A'        G'           ]   rows 0..n-1      (pivot > 0)
//       [ A          -reg I     0            ]   rows n..n+p-1    (pivot < 0)
//       [ G           0        -S/Z - reg I  ]   rows n+p..dim-1  (pivot < 0)
#pragma once
#include <string>
#include <vector>
#include "qp/qp_problem.hpp"

namespace trajgen {

enum class KktOrdering { amd, natural };

// Upper triangle of the permuted KKT matrix in CSC, every diagonal present
// (it is the last entry of its column), plus where each P, A, G value lands.
struct KktStructure {
  int dim = 0;
  std::vector<int> perm;     // perm[k] = original KKT row placed at position k
  std::vector<int> pinv;     // pinv[original] = k
  std::vector<int> colptr, rowind;
  std::vector<int> P_to_kkt, A_to_kkt, G_to_kkt;  // value index -> position in rowind
  int nnz() const { return colptr.back(); }
};

// Symbolic LDL' of the permuted KKT matrix (up-looking order).
struct SymbolicLdl {
  std::vector<int> parent;             // elimination tree, -1 at roots
  std::vector<int> L_colptr, L_rowind; // strictly lower L by columns, rows ascending
  // Row k of L: columns j (ascending) and the position of L(k,j) in L_rowind.
  std::vector<int> row_ptr, row_col, row_pos;
  long long factor_flops = 0;  // multiply-adds + multiplies + divisions
  long long solve_flops = 0;   // forward + diagonal + backward solve
  long long l_nnz() const { return L_colptr.back(); }
};

// The symmetric KKT pattern in original order (upper triangle, CSC).
void kkt_upper_pattern(const QpPattern& qp, std::vector<int>& colptr, std::vector<int>& rowind);
// Fill-reducing permutation of the KKT pattern: perm[k] = original index.
std::vector<int> kkt_ordering(const QpPattern& qp, KktOrdering ordering);
KktStructure build_kkt_structure(const QpPattern& qp, const std::vector<int>& perm);
SymbolicLdl symbolic_ldl(const KktStructure& kkt);
std::string ordering_name(KktOrdering ordering);

// Checks the pattern's invariants (sizes, sorted unique indices, P upper);
// throws InputError naming the matrix and the reason.
void validate_pattern(const QpPattern& qp);

}  // namespace trajgen
