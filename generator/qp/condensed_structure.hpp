// The condensed KKT form: a chosen set E of inequality rows (those with at
// most max_row_nnz entries; all of them at the limit) is eliminated
// analytically,
//
//   dz_E = W (G_E dx - r_E),   W = (S_E/Z_E + reg I)^-1   (diagonal, > 0)
//
//   [ P + reg I + G_E'WG_E   A'      G_K'          ]
//   [ A                     -reg I   0             ]
//   [ G_K                    0      -S_K/Z_K - reg ]
//
// with K the kept rows, so the factored matrix has dimension n + p + |K|.
// The pattern of G_E'WG_E is built symbolically here; the emitted C
// assembles its values from flat tables (for each eliminated row: its
// values and the position of every product pair), then factors it with the
// same up-looking LDL' as the full form.
#pragma once
#include <climits>
#include <vector>
#include "qp/kkt_structure.hpp"

namespace trajgen {

struct CondensedStructure {
  // kkt.dim = n + p + |K|; kkt.perm[k] is an index of the FULL KKT system
  // (x: j, y: n + i, kept z: n + p + row of G); kkt.pinv is over 0..dim-1 in
  // the order x, y, kept rows. colptr/rowind: permuted upper triangle,
  // diagonal last in each column. P_to_kkt / A_to_kkt: where each P / A value
  // lands; G_to_kkt: the same for G values of kept rows, -1 for eliminated.
  KktStructure kkt;
  std::vector<int> elim_rows;  // eliminated rows of G, ascending
  // Eliminated row e: G value indices g_val[g_ptr[e] .. g_ptr[e+1]-1] and
  // their columns g_col[..]; pair_pos lists, row after row and for a <= b
  // within the row (a-major), the position in kkt.rowind of g_a g_b.
  std::vector<int> g_ptr, g_val, g_col, pair_pos;
  long long assembly_flops = 0;  // per assembly of G_E'WG_E
  long long elim_g_nnz() const { return g_ptr.back(); }
};

// Condensed pattern of qp, rows with at most max_row_nnz entries eliminated,
// ordered by `ordering` (AMD on the condensed pattern).
CondensedStructure build_condensed_structure(const QpPattern& qp, KktOrdering ordering,
                                             int max_row_nnz = INT_MAX);

}  // namespace trajgen
