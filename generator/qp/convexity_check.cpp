#include "qp/convexity_check.hpp"

#include <algorithm>
#include <cmath>
#include <vector>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace trajgen {

// The test: P is PSD iff its Jacobi scaling M = D^-1 P D^-1 (unit diagonal)
// is, a statement that does not depend on the units of the variables. LDL'
// of M + S (S diagonal, AMD order, no pivoting) has positive pivots iff
// M + S is positive definite (Sylvester's inertia). P is called convex when
// that holds for S_ii = tol * (1 + off-diagonal entries in row i).
//
// Why S is that (tol = kConvexityTolerance = 1e-6):
//  * the data are printed: QPS files give 6-8 digits (VALUES.SIF has six
//    decimals on a unit diagonal). A P that is exactly PSD in the modeller's
//    hands can come back indefinite: VALUES, a "convex QP", has
//    lambda_min = -1.3e-5 (60 negative eigenvalues) as printed. If every
//    stored entry of M is within tol of a PSD matrix's, the error matrix E
//    has |E_ij| <= tol on the pattern, so by Gershgorin E + S is PSD and the
//    printed P passes: S is the smallest diagonal shift that guarantees no
//    false alarm under that model, and tol = 1e-6 covers half a unit in the
//    sixth decimal (5e-7);
//  * it is far above the rounding of the factorisation itself: LDL' of a
//    positive definite unit-diagonal matrix succeeds once lambda_min exceeds
//    about n^1.5 * u (Demmel; Higham, Accuracy and Stability, ch. 10), 2e-11
//    at n = 3000;
//  * a genuinely non-convex QP has a negative curvature of the order of its
//    entries (-1 on a unit diagonal, as in min -x^2 or [[1, 2], [2, 1]]),
//    orders of magnitude beyond tol times the entries per row.
// Margins measured on the Maros-Meszaros sets: tests/test_qp_truth.cpp "[.margin]".
//
// Variables whose diagonal is zero or below tol * max|P_ij| (LP variables)
// are scaled by max|P_ij| instead, so that the test is relative to the
// largest entry for them, as it would be without scaling.
ConvexityResult check_convexity(const CscPattern& P, const std::vector<double>& values, double tolerance) {
  const int n = P.cols;
  ConvexityResult result;
  double largest = 0.0;
  for (double v : values) largest = std::max(largest, std::abs(v));
  if (n == 0 || largest == 0.0) return result;  // an LP: convex

  std::vector<double> diag(n, 0.0);
  for (int j = 0; j < n; ++j)
    for (int k = P.colptr[j]; k < P.colptr[j + 1]; ++k)
      if (P.rowind[k] == j) diag[j] = values[k];
  std::vector<int> off_diagonal(n, 0);
  for (int j = 0; j < n; ++j)
    for (int k = P.colptr[j]; k < P.colptr[j + 1]; ++k)
      if (P.rowind[k] != j && values[k] != 0.0) {
        ++off_diagonal[j];
        ++off_diagonal[P.rowind[k]];
      }
  std::vector<double> inv_scale(n);
  for (int j = 0; j < n; ++j)
    inv_scale[j] = 1.0 / std::sqrt(diag[j] > tolerance * largest ? diag[j] : largest);

  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(values.size() + n);
  for (int j = 0; j < n; ++j) {
    entries.emplace_back(j, j, tolerance * (1 + off_diagonal[j]));
    for (int k = P.colptr[j]; k < P.colptr[j + 1]; ++k) {
      const int i = P.rowind[k];
      if (i <= j) entries.emplace_back(i, j, values[k] * inv_scale[i] * inv_scale[j]);
    }
  }
  Eigen::SparseMatrix<double> M(n, n);
  M.setFromTriplets(entries.begin(), entries.end());  // sums the shift into the diagonal

  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::AMDOrdering<int>> ldlt(M);
  const Eigen::VectorXd pivots = ldlt.info() == Eigen::Success ? Eigen::VectorXd(ldlt.vectorD())
                                                                : Eigen::VectorXd();
  if (ldlt.info() != Eigen::Success) {  // an exactly zero pivot: not positive definite
    result.convex = false;
    return result;
  }
  for (int k = 0; k < n; ++k) {
    if (!(pivots[k] > 0.0)) {  // also catches NaN
      result.convex = false;
      result.pivot = ldlt.permutationPinv().indices()[k];
      result.pivot_value = pivots[k];
      return result;
    }
  }
  return result;
}

}  // namespace trajgen
