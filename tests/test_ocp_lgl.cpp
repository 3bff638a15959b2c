// LGL nodes, weights and differentiation matrix (generator/ocp/lgl.hpp)
// against closed forms (N = 4, 8), quadrature exactness up to degree 2N - 1
// (and not at 2N), exact differentiation of polynomials up to degree N, and
// the barycentric Lagrange interpolant through the nodes exact on them too.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "ocp/lgl.hpp"

using trajgen::ocp::LglGrid;
using trajgen::ocp::lgl_grid;

namespace {

// Horner on coefficients c[0] + c[1] x + ...
double poly(const std::vector<double>& c, double x) {
  double s = 0.0;
  for (std::size_t k = c.size(); k-- > 0;) s = s * x + c[k];
  return s;
}
std::vector<double> derivative(const std::vector<double>& c) {
  std::vector<double> d;
  for (std::size_t k = 1; k < c.size(); ++k) d.push_back(static_cast<double>(k) * c[k]);
  if (d.empty()) d.push_back(0.0);
  return d;
}

double sum_of(const std::vector<double>& v) {
  long double s = 0.0L;
  for (double x : v) s += x;
  return static_cast<double>(s);
}

}  // namespace

TEST_CASE("LGL N = 4: nodes 0, +-sqrt(3/7), +-1; weights 1/10, 49/90, 32/45", "[ocp][lgl]") {
  const LglGrid g = lgl_grid(4);
  REQUIRE(g.nodes.size() == 5);
  const double r = std::sqrt(3.0 / 7.0);
  const double nodes[] = {-1.0, -r, 0.0, r, 1.0};
  const double weights[] = {1.0 / 10, 49.0 / 90, 32.0 / 45, 49.0 / 90, 1.0 / 10};
  for (int i = 0; i < 5; ++i) {
    INFO(i);
    CHECK(std::fabs(g.nodes[i] - nodes[i]) <= 2e-16);
    CHECK(std::fabs(g.weights[i] - weights[i]) <= 4e-16);
  }
  CHECK(g.nodes[0] == -1.0);
  CHECK(g.nodes[2] == 0.0);
  CHECK(g.nodes[4] == 1.0);
  // The corners of D: -+N(N+1)/4 = -+5.
  CHECK(g.D(0, 0) == -5.0);
  CHECK(g.D(4, 4) == 5.0);
  // An interior diagonal is 0; D_01 = P_4(-1) / (P_4(-r) (-1 + r)).
  // P_4(x) = (35x^4 - 30x^2 + 3)/8; at x^2 = 3/7: (45/7 - 90/7 + 21/7)/8 = -3/7.
  CHECK(g.D(2, 2) == 0.0);
  CHECK(g.D(0, 1) == Approx(1.0 / ((-3.0 / 7) * (-1.0 + r))).epsilon(1e-15));
}

TEST_CASE("LGL N = 8: the roots of P_8' and the closed-form weights", "[ocp][lgl]") {
  const LglGrid g = lgl_grid(8);
  REQUIRE(g.nodes.size() == 9);
  // P_8 = (6435x^8 - 12012x^6 + 6930x^4 - 1260x^2 + 35)/128, so
  // P_8'(x) = (9/16) x (715u^3 - 1001u^2 + 385u - 35), u = x^2.
  const auto cubic = [](double u) { return ((715 * u - 1001) * u + 385) * u - 35; };
  const auto p8 = [](double x) {
    const double u = x * x;
    return ((((6435 * u - 12012) * u + 6930) * u - 1260) * u + 35) / 128;
  };
  // Published values (Abramowitz & Stegun 25.4.32, Lobatto n = 9).
  const double known_nodes[] = {0.0, 0.363117463826178158710752068709, 0.677186279510737753445885427091,
                                0.899757995411460157312345244418, 1.0};
  const double known_weights[] = {0.371519274376417233560090702948, 0.346428510973046345115131532140,
                                  0.274538712500161735280705618579, 0.165495361560805525046339720029,
                                  0.0277777777777777777777777777778};
  for (int k = 0; k <= 4; ++k) {
    const double x = g.nodes[4 + k];
    INFO(k);
    CHECK(std::fabs(x - known_nodes[k]) <= 2e-16);
    CHECK(g.nodes[4 - k] == -x);  // symmetric exactly
    if (k >= 1 && k <= 3) CHECK(std::fabs(cubic(x * x)) <= 1e-12);
    CHECK(std::fabs(g.weights[4 + k] - known_weights[k]) <= 4e-16);
    CHECK(g.weights[4 - k] == g.weights[4 + k]);
    // w = 2 / (N (N+1) P_N(x)^2), evaluated from the explicit polynomial.
    CHECK(g.weights[4 + k] == Approx(2.0 / (72.0 * p8(x) * p8(x))).epsilon(1e-14));
  }
  CHECK(g.weights[0] == Approx(1.0 / 36).epsilon(1e-16));  // 2 / (N (N+1))
  CHECK(g.weights[4] == Approx(32768.0 / 88200.0).epsilon(1e-15));  // P_8(0) = 35/128
  CHECK(sum_of(g.weights) == Approx(2.0).epsilon(1e-15));
}

TEST_CASE("LGL nodes: ascending, symmetric, roots of (1 - x^2) P_N'; weights positive, sum 2", "[ocp][lgl]") {
  for (int n : {1, 2, 3, 5, 7, 10, 16, 30, 31, 64, 100}) {
    INFO("N = " << n);
    const LglGrid g = lgl_grid(n);
    REQUIRE(g.nodes.size() == static_cast<std::size_t>(n + 1));
    CHECK(g.nodes.front() == -1.0);
    CHECK(g.nodes.back() == 1.0);
    for (int i = 0; i <= n; ++i) {
      if (i > 0) CHECK(g.nodes[i] > g.nodes[i - 1]);
      CHECK(g.nodes[n - i] == -g.nodes[i]);
      CHECK(g.weights[i] > 0.0);
      CHECK(g.weights[n - i] == g.weights[i]);
      if (i > 0 && i < n) {
        // (1 - x^2) P_N' = N (P_{N-1} - x P_N) vanishes at the interior nodes.
        long double p_prev;
        const long double x = g.nodes[i];
        const long double p = trajgen::ocp::legendre(n, x, &p_prev);
        CHECK(std::fabs(static_cast<double>(n * (p_prev - x * p))) <= 1e-13 * n * n);
      }
    }
    CHECK(g.weights.front() == Approx(2.0 / (n * (n + 1.0))).epsilon(1e-15));
    CHECK(sum_of(g.weights) == Approx(2.0).epsilon(1e-14));
  }
}

TEST_CASE("LGL quadrature is exact on monomials up to degree 2N - 1, not at 2N", "[ocp][lgl]") {
  for (int n : {1, 2, 4, 8, 15, 30}) {
    const LglGrid g = lgl_grid(n);
    for (int k = 0; k <= 2 * n; ++k) {
      long double q = 0.0L;
      for (int i = 0; i <= n; ++i) q += static_cast<long double>(g.weights[i]) * std::pow((long double)g.nodes[i], k);
      const double exact = k % 2 == 1 ? 0.0 : 2.0 / (k + 1);
      INFO("N = " << n << ", x^" << k << ": " << static_cast<double>(q) << " vs " << exact);
      if (k <= 2 * n - 1) CHECK(std::fabs(static_cast<double>(q) - exact) <= 1e-14);
      // x^2N itself: the error shrinks like 4^-N, visible in doubles for small N only.
      else if (n <= 8) CHECK(std::fabs(static_cast<double>(q) - exact) > 1e-4 * exact);
    }
    // A degree-2N polynomial the rule misses for every N: (1 - x^2) P_N'(x)^2
    // vanishes at every node, but its integral is N (N+1) * 2 / (2N + 1)
    // (integrate by parts with Legendre's equation).
    long double q = 0.0L;
    for (int i = 0; i <= n; ++i) {
      long double p_prev;
      const long double x = g.nodes[i];
      const long double p = trajgen::ocp::legendre(n, x, &p_prev);
      const long double f = n * (p_prev - x * p);  // = (1 - x^2) P_N'
      q += g.weights[i] * (i == 0 || i == n ? 0.0L : f * f / (1 - x * x));
    }
    const double integral = 2.0 * n * (n + 1) / (2 * n + 1);
    INFO("N = " << n << ": rule " << static_cast<double>(q) << ", integral " << integral);
    CHECK(std::fabs(static_cast<double>(q)) < 1e-12 * integral);
  }
}

TEST_CASE("LGL differentiation matrix: exact on polynomials up to degree N, rows sum to 0", "[ocp][lgl]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coef(-1.0, 1.0);
  for (int n : {1, 2, 4, 8, 15, 30}) {
    const LglGrid g = lgl_grid(n);
    INFO("N = " << n);
    for (int i = 0; i <= n; ++i) {
      long double row = 0.0L, scale = 0.0L;
      for (int j = 0; j <= n; ++j) {
        row += g.D(i, j);
        scale += std::fabs(g.D(i, j));
      }
      CHECK(std::fabs(static_cast<double>(row)) <= 1e-15 * static_cast<double>(scale));
    }
    // Monomials x^k, k <= N, then random polynomials of degree N.
    std::vector<std::vector<double>> polys;
    for (int k = 0; k <= n; ++k) {
      std::vector<double> c(k + 1, 0.0);
      c[k] = 1.0;
      polys.push_back(c);
    }
    for (int r = 0; r < 5; ++r) {
      std::vector<double> c(n + 1);
      for (double& v : c) v = coef(rng);
      polys.push_back(c);
    }
    for (const auto& c : polys) {
      const std::vector<double> dc = derivative(c);
      for (int i = 0; i <= n; ++i) {
        long double s = 0.0L;
        for (int j = 0; j <= n; ++j) s += static_cast<long double>(g.D(i, j)) * poly(c, g.nodes[j]);
        CHECK(std::fabs(static_cast<double>(s) - poly(dc, g.nodes[i])) <= 1e-12 * n * n);
      }
    }
    // Not exact at degree N + 1: f = (1 - x^2) P_N' = N (P_{N-1} - x P_N)
    // vanishes at every node, so D f = 0, while f' = -N (N+1) P_N is -+N (N+1)
    // at the ends.
    for (int i : {0, n}) {
      long double s = 0.0L;
      for (int j = 0; j <= n; ++j) {
        long double p_prev;
        const long double p = trajgen::ocp::legendre(n, g.nodes[j], &p_prev);
        s += static_cast<long double>(g.D(i, j)) * n * (p_prev - g.nodes[j] * p);
      }
      const double exact = -n * (n + 1.0) * static_cast<double>(trajgen::ocp::legendre(n, g.nodes[i]));
      CHECK(std::fabs(static_cast<double>(s)) < 1e-9 * n * n);
      CHECK(std::fabs(exact) == Approx(n * (n + 1.0)));
    }
  }
}

TEST_CASE("LGL interpolation: the cardinals reproduce polynomials up to degree N, not N + 1", "[ocp][lgl]") {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> coef(-1.0, 1.0), where(-1.0, 1.0);
  for (int n : {1, 2, 4, 8, 15, 30}) {
    const LglGrid g = lgl_grid(n);
    INFO("N = " << n);
    // The weights are those D is built from: D_ij = (b_j / b_i) / (tau_i - tau_j).
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j)
        if (i != j)
          CHECK(g.D(i, j) == Approx(g.barycentric[j] / g.barycentric[i] / (g.nodes[i] - g.nodes[j])).epsilon(1e-13));
    std::vector<double> c(n + 1);
    for (double& v : c) v = coef(rng);
    for (int k = 0; k < 50; ++k) {
      const double tau = where(rng);
      const std::vector<long double> l = trajgen::ocp::lagrange_cardinals(g, tau);
      long double one = 0.0L, p = 0.0L;
      for (int j = 0; j <= n; ++j) {
        one += l[j];
        p += l[j] * poly(c, g.nodes[j]);
      }
      CHECK(std::fabs(static_cast<double>(one) - 1.0) <= 1e-14);
      CHECK(std::fabs(static_cast<double>(p) - poly(c, tau)) <= 1e-13 * n);
    }
    // Degree N + 1: f = (1 - x^2) P_N' is zero at every node, so its
    // interpolant is 0, while f(0.5 (tau_0 + tau_1)) is not.
    const double mid = 0.5 * (g.nodes[0] + g.nodes[1]);
    long double p_prev;
    const long double pn = trajgen::ocp::legendre(n, mid, &p_prev);
    CHECK(std::fabs(static_cast<double>(n * (p_prev - mid * pn))) > 1e-3);
    // At a node it is that node's value exactly.
    const std::vector<long double> at = trajgen::ocp::lagrange_cardinals(g, g.nodes[n / 2]);
    for (int j = 0; j <= n; ++j) CHECK(at[j] == (j == n / 2 ? 1.0L : 0.0L));
  }
}

TEST_CASE("lgl_grid refuses a degree outside 1..256", "[ocp][lgl]") {
  CHECK_THROWS_AS(lgl_grid(0), std::invalid_argument);
  CHECK_THROWS_AS(lgl_grid(-3), std::invalid_argument);
  CHECK_THROWS_AS(lgl_grid(trajgen::ocp::kMaxLglDegree + 1), std::invalid_argument);
  CHECK(lgl_grid(trajgen::ocp::kMaxLglDegree).nodes.size() == trajgen::ocp::kMaxLglDegree + 1u);
}
