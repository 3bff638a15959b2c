// Is the QP's P positive semidefinite? The emitted interior-point solver
// assumes it is; on an indefinite P it can stop at a KKT point and call it
// "solved" with a wrong objective, so `trajgen qp` asks first, on the host.
#pragma once
#include "qp/qp_problem.hpp"

namespace trajgen {

struct ConvexityResult {
  bool convex = true;
  int pivot = -1;             // when not convex: a variable whose pivot was not positive
  double pivot_value = 0.0;   // that pivot, in the Jacobi-scaled matrix (unit diagonal)
};

// The relative tolerance of the test (see convexity_check.cpp for why).
constexpr double kConvexityTolerance = 1e-6;

// P (n x n, upper triangle CSC as in QpPattern) is taken as convex when its
// Jacobi scaling plus tol * (1 + off-diagonal entries of the row) on the
// diagonal has an LDL' factorisation with positive pivots: P is within tol
// (relative to its diagonal) of a PSD matrix in every entry.
ConvexityResult check_convexity(const CscPattern& P, const std::vector<double>& values,
                                double tolerance = kConvexityTolerance);

}  // namespace trajgen
