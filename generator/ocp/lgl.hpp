// Legendre-Gauss-Lobatto (LGL) collocation on [-1, 1] (docs/ocp.md): the
// N + 1 nodes, the quadrature weights and the differentiation matrix that
// the pseudospectral transcription of problem.md Sec. 4 is built from.
// Computed in long double and rounded once, so that each entry is within a
// few ulp of its exact value; the generator emits them as C literals.
#pragma once
#include <vector>

namespace trajgen::ocp {

// Largest N accepted: beyond it the nodes cluster within 1e-4 of +-1 and
// the differentiation matrix grows like N^2; a spec has far fewer.
constexpr int kMaxLglDegree = 256;

struct LglGrid {
  int n = 0;                    // N: the degree; there are N + 1 nodes
  std::vector<double> nodes;    // tau_0 = -1 < tau_1 < ... < tau_N = 1
  std::vector<double> weights;  // w_i = 2 / (N (N+1) P_N(tau_i)^2), sum 2
  std::vector<double> d;        // D, row-major (N+1) x (N+1): (D p)_i = p'(tau_i) for deg p <= N
  std::vector<double> barycentric;  // b_i = 1 / P_N(tau_i): D_ij = (b_j / b_i) / (tau_i - tau_j)
  double D(int i, int j) const { return d[static_cast<std::size_t>(i) * (n + 1) + j]; }
};

// P_n(x) by the three-term recurrence; *p_prev (may be null) gets P_{n-1}(x).
long double legendre(int n, long double x, long double* p_prev = nullptr);

// The grid for degree n, 1 <= n <= kMaxLglDegree; throws std::invalid_argument
// otherwise.
LglGrid lgl_grid(int n);

// The Lagrange cardinal functions of the nodes at tau, l_j(tau) (sum 1), by
// the barycentric formula: the degree-N polynomial through values p_j at the
// nodes is sum_j l_j(tau) p_j there. Exact (l_j = delta) at a node.
std::vector<long double> lagrange_cardinals(const LglGrid& g, double tau);

}  // namespace trajgen::ocp
