// Dense matrices for the NLP derivative tests (geometric and OCP): an NLP's
// triplet Jacobian made dense, and the row-scaled comparison of an exact
// matrix with its finite-difference approximation.
#pragma once
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace trajgen::ipopt::test {

struct Dense {
  int rows, cols;
  std::vector<double> a;
  Dense(int r, int c) : rows(r), cols(c), a(static_cast<size_t>(r) * static_cast<size_t>(c), 0.0) {}
  Dense(int r, int c, std::vector<double> values) : rows(r), cols(c), a(std::move(values)) {}
  double& at(int r, int c) { return a[static_cast<size_t>(r) * static_cast<size_t>(cols) + static_cast<size_t>(c)]; }
  double at(int r, int c) const { return a[static_cast<size_t>(r) * static_cast<size_t>(cols) + static_cast<size_t>(c)]; }
};

// The Jacobian at the NLP's current point (duplicate triplets add up).
template <class Nlp>
Dense jacobian_dense(const Nlp& nlp) {
  Dense J(nlp.constraints(), nlp.variables());
  std::vector<double> v(nlp.jacobian_rows().size());
  nlp.jacobian_values(v.data());
  for (size_t e = 0; e < v.size(); ++e) J.at(nlp.jacobian_rows()[e], nlp.jacobian_cols()[e]) += v[e];
  return J;
}

// Entry-wise |exact - approx| <= tol * (scale of that row), scale >= 1.
inline void require_close_rows(const Dense& exact, const Dense& approx, double tol, const char* what = "") {
  for (int r = 0; r < exact.rows; ++r) {
    double scale = 1.0;
    for (int c = 0; c < exact.cols; ++c) scale = std::max(scale, std::fabs(exact.at(r, c)));
    for (int c = 0; c < exact.cols; ++c) {
      INFO(what << " row " << r << " col " << c << " exact " << exact.at(r, c) << " finite difference "
                << approx.at(r, c));
      REQUIRE(std::fabs(exact.at(r, c) - approx.at(r, c)) <= tol * scale);
    }
  }
}

// sigma grad f + J' lambda at the NLP's current point, from its gradient
// and Jacobian alone.
template <class Nlp>
std::vector<double> lagrangian_gradient(const Nlp& nlp, double sigma, const std::vector<double>& lambda) {
  std::vector<double> g(static_cast<size_t>(nlp.variables()));
  nlp.objective_gradient(g.data());
  for (double& v : g) v *= sigma;
  const Dense J = jacobian_dense(nlp);
  for (int r = 0; r < J.rows; ++r)
    for (int c = 0; c < J.cols; ++c) g[static_cast<size_t>(c)] += lambda[static_cast<size_t>(r)] * J.at(r, c);
  return g;
}

// The NLP's gradient, Jacobian and Hessian of the Lagrangian (sigma, lambda
// fixed: lambda_r = sin(1.7 r + 0.3), sigma = 0.8) at w against central
// differences of its objective, its rows and lagrangian_gradient, each NLP
// made fresh by make() (so no state carries over); step(c): the step of
// unknown c. Returns the exact Jacobian for further checks.
template <class MakeNlp>
Dense require_derivatives_match(const MakeNlp& make, const std::vector<double>& w,
                                const std::function<double(int)>& step) {
  auto nlp = make();
  const int n = nlp.variables(), m = nlp.constraints();
  REQUIRE(nlp.set_point(w.data()));
  std::vector<double> grad(static_cast<size_t>(n));
  nlp.objective_gradient(grad.data());
  const Dense J = jacobian_dense(nlp);
  std::vector<double> lambda(static_cast<size_t>(m));
  for (int r = 0; r < m; ++r) lambda[static_cast<size_t>(r)] = std::sin(1.7 * r + 0.3);
  const double sigma = 0.8;
  std::vector<double> hess(static_cast<size_t>(nlp.hessian_nonzeros()));
  nlp.hessian_values(sigma, lambda.data(), hess.data());
  Dense exact_hess(n, n);
  for (int e = 0; e < nlp.hessian_nonzeros(); ++e) {
    const int r = nlp.hessian_rows()[static_cast<size_t>(e)], c = nlp.hessian_cols()[static_cast<size_t>(e)];
    REQUIRE(r >= c);  // the lower triangle
    exact_hess.at(r, c) += hess[static_cast<size_t>(e)];
    if (r != c) exact_hess.at(c, r) += hess[static_cast<size_t>(e)];
  }
  Dense fd_grad(1, n), fd_jac(m, n), fd_hess(n, n);
  for (int c = 0; c < n; ++c) {
    const double h = step(c);
    std::vector<double> wp = w, wm = w;
    wp[static_cast<size_t>(c)] += h;
    wm[static_cast<size_t>(c)] -= h;
    auto p = make();
    auto q = make();
    REQUIRE(p.set_point(wp.data()));
    REQUIRE(q.set_point(wm.data()));
    fd_grad.at(0, c) = (p.objective() - q.objective()) / (2 * h);
    std::vector<double> gp(static_cast<size_t>(m)), gq(static_cast<size_t>(m));
    p.constraint_values(gp.data());
    q.constraint_values(gq.data());
    for (int r = 0; r < m; ++r) fd_jac.at(r, c) = (gp[static_cast<size_t>(r)] - gq[static_cast<size_t>(r)]) / (2 * h);
    const std::vector<double> lp = lagrangian_gradient(p, sigma, lambda), lq = lagrangian_gradient(q, sigma, lambda);
    for (int r = 0; r < n; ++r) fd_hess.at(r, c) = (lp[static_cast<size_t>(r)] - lq[static_cast<size_t>(r)]) / (2 * h);
  }
  require_close_rows(Dense(1, n, grad), fd_grad, 1e-6, "gradient");
  require_close_rows(J, fd_jac, 1e-6, "Jacobian");
  require_close_rows(exact_hess, fd_hess, 1e-5, "Hessian");
  return J;
}

}  // namespace trajgen::ipopt::test
