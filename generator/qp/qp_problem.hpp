// A convex QP   minimise 1/2 x'Px + q'x  s.t.  A x = b,  G x <= h
// as the generator sees it: a fixed sparsity pattern (what is emitted) and
// values (what the emitted solver is given at run time).
#pragma once
#include <vector>

namespace trajgen {

// Compressed sparse column pattern, zero-based, row indices sorted and
// unique within each column.
struct CscPattern {
  int rows = 0, cols = 0;
  std::vector<int> colptr;  // size cols + 1
  std::vector<int> rowind;  // size colptr[cols]
  int nnz() const { return colptr.empty() ? 0 : colptr.back(); }
};

struct QpPattern {
  int n = 0, p = 0, m = 0;
  CscPattern P;  // n x n, upper triangle only (diagonal included)
  CscPattern A;  // p x n
  CscPattern G;  // m x n
};

// Values in the order of the pattern's rowind arrays.
struct QpInstance {
  QpPattern pattern;
  std::vector<double> P, q, A, b, G, h;
  double objective_constant = 0.0;  // c0 (QPS files); added to reported objectives
};

}  // namespace trajgen
