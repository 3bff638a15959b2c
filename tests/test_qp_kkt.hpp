// The KKT conditions of a QP at a solver's answer, checked independently of
// the solver (tests/test_qp_random.cpp, tests/test_ocp_structure.cpp).
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>
#include "qp/qp_harness.hpp"

namespace trajgen {

struct KktResiduals {
  double stationarity = 0, equality = 0, inequality = 0, complementarity = 0, min_z = 0, scale = 1;
};

// Infinity norms of the KKT conditions at (x, y, z), relative to the data's size.
inline KktResiduals kkt_residuals(const QpInstance& qp, const QpRunResult& r) {
  const QpPattern& p = qp.pattern;
  std::vector<double> grad(qp.q), Ax(p.p, 0.0), Gx(p.m, 0.0);
  for (int j = 0; j < p.n; ++j) {
    for (int t = p.P.colptr[j]; t < p.P.colptr[j + 1]; ++t) {
      int i = p.P.rowind[t];
      grad[i] += qp.P[t] * r.x[j];
      if (i != j) grad[j] += qp.P[t] * r.x[i];
    }
    for (int t = p.A.colptr[j]; t < p.A.colptr[j + 1]; ++t) {
      grad[j] += qp.A[t] * r.y[p.A.rowind[t]];
      Ax[p.A.rowind[t]] += qp.A[t] * r.x[j];
    }
    for (int t = p.G.colptr[j]; t < p.G.colptr[j + 1]; ++t) {
      grad[j] += qp.G[t] * r.z[p.G.rowind[t]];
      Gx[p.G.rowind[t]] += qp.G[t] * r.x[j];
    }
  }
  KktResiduals k;
  for (double g : grad) k.stationarity = std::max(k.stationarity, std::abs(g));
  for (int i = 0; i < p.p; ++i) k.equality = std::max(k.equality, std::abs(Ax[i] - qp.b[i]));
  k.min_z = p.m ? *std::min_element(r.z.begin(), r.z.end()) : 0.0;
  for (int i = 0; i < p.m; ++i) {
    k.inequality = std::max(k.inequality, Gx[i] - qp.h[i]);
    k.complementarity = std::max(k.complementarity, std::abs(r.z[i] * (qp.h[i] - Gx[i])));
  }
  for (double v : qp.q) k.scale = std::max(k.scale, std::abs(v));
  for (double v : qp.h) k.scale = std::max(k.scale, std::abs(v));
  return k;
}

}  // namespace trajgen
