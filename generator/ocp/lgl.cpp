// LGL nodes, weights and differentiation matrix (lgl.hpp).
#include "ocp/lgl.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace trajgen::ocp {

long double legendre(int n, long double x, long double* p_prev) {
  // (k+1) P_{k+1} = (2k+1) x P_k - k P_{k-1}, P_0 = 1, P_1 = x.
  long double prev = 1.0L, cur = x;
  if (n == 0) {
    if (p_prev) *p_prev = 0.0L;
    return 1.0L;
  }
  for (int k = 1; k < n; ++k) {
    const long double next = ((2 * k + 1) * x * cur - k * prev) / (k + 1);
    prev = cur;
    cur = next;
  }
  if (p_prev) *p_prev = prev;
  return cur;
}

LglGrid lgl_grid(int n) {
  if (n < 1 || n > kMaxLglDegree)
    throw std::invalid_argument("lgl_grid: degree " + std::to_string(n) + " outside 1.." +
                                std::to_string(kMaxLglDegree));
  const long double pi = 3.141592653589793238462643383279502884L;
  const int m = n + 1;
  std::vector<long double> x(m), pn(m);
  // The interior nodes are the roots of f = (1 - x^2) P_N'(x) = N (P_{N-1} - x P_N)
  // other than +-1; f' = -N (N+1) P_N (Legendre's equation), so Newton's step
  // is (x P_N - P_{N-1}) / ((N+1) P_N). The Chebyshev-Gauss-Lobatto points
  // -cos(pi i / N) start each root close enough for quadratic convergence.
  for (int i = 0; i < m; ++i) {
    long double xi = -std::cos(pi * i / n);
    if (i > 0 && i < n) {
      for (int it = 0; it < 100; ++it) {
        long double p_prev;
        const long double p = legendre(n, xi, &p_prev);
        const long double step = (xi * p - p_prev) / ((n + 1) * p);
        xi -= step;
        if (std::fabs(step) <= 1e-19L) break;
      }
    }
    x[i] = xi;
  }
  x[0] = -1.0L;
  x[n] = 1.0L;
  // The nodes are symmetric about 0; make them so exactly (an odd N has no
  // middle node, an even N has tau_{N/2} = 0).
  for (int i = 0; i < m / 2; ++i) {
    const long double a = 0.5L * (x[n - i] - x[i]);
    x[i] = -a;
    x[n - i] = a;
  }
  if (n % 2 == 0) x[n / 2] = 0.0L;
  for (int i = 0; i < m; ++i) pn[i] = legendre(n, x[i]);

  LglGrid g;
  g.n = n;
  g.nodes.resize(m);
  g.weights.resize(m);
  g.d.assign(static_cast<std::size_t>(m) * m, 0.0);
  g.barycentric.resize(m);
  const long double nn1 = static_cast<long double>(n) * (n + 1);
  for (int i = 0; i < m; ++i) {
    g.nodes[i] = static_cast<double>(x[i]);
    g.weights[i] = static_cast<double>(2.0L / (nn1 * pn[i] * pn[i]));
    g.barycentric[i] = static_cast<double>(1.0L / pn[i]);
    for (int j = 0; j < m; ++j) {
      long double dij = 0.0L;
      if (i != j) dij = pn[i] / (pn[j] * (x[i] - x[j]));
      else if (i == 0) dij = -nn1 / 4;
      else if (i == n) dij = nn1 / 4;
      g.d[static_cast<std::size_t>(i) * m + j] = static_cast<double>(dij);
    }
  }
  return g;
}

std::vector<long double> lagrange_cardinals(const LglGrid& g, double tau) {
  const int m = g.n + 1;
  std::vector<long double> l(m, 0.0L);
  long double sum = 0.0L;
  for (int j = 0; j < m; ++j) {
    const long double gap = static_cast<long double>(tau) - g.nodes[j];
    if (gap == 0.0L) {  // at a node the polynomial takes the node's value
      std::fill(l.begin(), l.end(), 0.0L);
      l[j] = 1.0L;
      return l;
    }
    l[j] = g.barycentric[j] / gap;
    sum += l[j];
  }
  for (long double& v : l) v /= sum;
  return l;
}

}  // namespace trajgen::ocp
