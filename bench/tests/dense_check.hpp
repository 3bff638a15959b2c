// Dense matrices for the NLP derivative tests (geometric and OCP): an NLP's
// triplet Jacobian made dense, and the row-scaled comparison of an exact
// matrix with its finite-difference approximation.
#pragma once
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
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

}  // namespace trajgen::ipopt::test
