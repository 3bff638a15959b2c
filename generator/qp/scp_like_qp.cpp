#include "qp/scp_like_qp.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include "qp/csc_builder.hpp"

namespace trajgen {

QpPattern scp_like_pattern(const ScpLikeSize& size) {
  const int N = size.points, nvar = 4 * N, n = nvar + size.slacks;
  CscBuilder P(n), A(n), G(n);
  auto point_var = [&](int i, int k) { return 4 * std::clamp(i, 0, N - 1) + k; };
  // Hessian: 4x4 blocks on and next to the diagonal (spacing terms couple neighbours).
  for (int i = 0; i < N; ++i)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        int r = point_var(i, a), c = point_var(i, b);
        if (r <= c) P.add(r, c, 1.0);
        if (i + 1 < N) P.add(std::min(r, point_var(i + 1, b)), std::max(r, point_var(i + 1, b)), 1.0);
      }
  int m = 0;
  // Elastic slacks belong to a point (about three per point), as in the SCP.
  auto slack_of = [&](int i, int kind) {
    int per_point = std::max(1, size.slacks / N);
    return nvar + std::min(size.slacks - 1, i * per_point + kind % per_point);
  };
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < size.obstacles; ++j, ++m) {
      for (int k = 0; k < 3; ++k) G.add(m, point_var(i, k), 1.0);
      if (size.slacks > 0) G.add(m, slack_of(i, 0), 1.0);
    }
  for (int r = 0; r < size.coupling_rows; ++r, ++m) {
    int i = r % N;
    for (int d = -1; d <= 1; ++d)
      for (int k = 0; k < 4; ++k) G.add(m, point_var(i + d, k), 1.0);
    if (size.slacks > 0) G.add(m, slack_of(i, 1 + r / N), 1.0);
  }
  for (int s = 0; s < size.slacks; ++s, ++m) G.add(m, nvar + s, 1.0);
  for (int r = 0; r < size.bound_rows; ++r, ++m) G.add(m, r % nvar, 1.0);
  for (int r = 0; r < size.equalities; ++r) {
    int i = (r * 7) % N;
    for (int d = 0; d <= 1; ++d)
      for (int k = 0; k < 4; ++k) A.add(r, point_var(i + d, k), 1.0);
  }
  QpPattern pat;
  pat.n = n;
  pat.p = size.equalities;
  pat.m = m;
  std::vector<double> dummy;
  P.finish(n, pat.P, dummy);
  A.finish(pat.p, pat.A, dummy);
  G.finish(pat.m, pat.G, dummy);
  return pat;
}

KnownOptimumQp make_known_optimum_qp(const QpPattern& pat, std::uint64_t seed, bool badly_scaled) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.1, 1.0);
  const int n = pat.n;
  KnownOptimumQp k;
  QpInstance& qp = k.qp;
  qp.pattern = pat;
  // Column scales spread the Hessian over orders of magnitude when asked.
  std::vector<double> scale(n, 1.0);
  if (badly_scaled)
    for (double& s : scale) s = std::pow(10.0, 3.5 * pos(rng) - 1.5);
  // P = diag + sum over off-diagonal pattern entries of w (e_i + sign e_j)(.)':
  // positive semidefinite on exactly the pattern, scaled as D P D.
  std::vector<double> diag(n, 0.0);
  qp.P.assign(pat.P.nnz(), 0.0);
  for (int j = 0; j < n; ++j)
    for (int t = pat.P.colptr[j]; t < pat.P.colptr[j + 1]; ++t) {
      int i = pat.P.rowind[t];
      if (i == j) continue;
      double w = 0.2 * pos(rng), sign = u(rng) < 0 ? -1.0 : 1.0;
      qp.P[t] = sign * w;
      diag[i] += w;
      diag[j] += w;
    }
  for (int j = 0; j < n; ++j)
    for (int t = pat.P.colptr[j]; t < pat.P.colptr[j + 1]; ++t)
      if (pat.P.rowind[t] == j) qp.P[t] = diag[j] + pos(rng);
  for (int j = 0; j < n; ++j)
    for (int t = pat.P.colptr[j]; t < pat.P.colptr[j + 1]; ++t) qp.P[t] *= scale[j] * scale[pat.P.rowind[t]];
  qp.A.resize(pat.A.nnz());
  qp.G.resize(pat.G.nnz());
  for (double& v : qp.A) v = u(rng);
  for (double& v : qp.G) v = u(rng);
  // Singleton rows as +-1 bounds, like the real ones.
  std::vector<int> row_count(pat.m, 0);
  for (int r : pat.G.rowind) row_count[r]++;
  for (size_t t = 0; t < qp.G.size(); ++t)
    if (row_count[pat.G.rowind[t]] == 1) qp.G[t] = qp.G[t] < 0 ? -1.0 : 1.0;
  k.x.resize(n);
  for (double& v : k.x) v = 10.0 * u(rng);
  k.y.resize(pat.p);
  for (double& v : k.y) v = u(rng);
  k.z.assign(pat.m, 0.0);
  std::vector<double> s(pat.m, 0.0);
  for (int r = 0; r < pat.m; ++r) {
    if (u(rng) < -0.4) k.z[r] = (badly_scaled ? 100.0 : 1.0) * pos(rng);  // active (30 %)
    else s[r] = pos(rng);
  }
  // b = A x*, h = G x* + s*, q = -(P x* + A'y* + G'z*).
  qp.b.assign(pat.p, 0.0);
  qp.h = s;
  qp.q.assign(n, 0.0);
  std::vector<double> Px(n, 0.0);
  for (int j = 0; j < n; ++j) {
    for (int t = pat.P.colptr[j]; t < pat.P.colptr[j + 1]; ++t) {
      int i = pat.P.rowind[t];
      Px[i] += qp.P[t] * k.x[j];
      if (i != j) Px[j] += qp.P[t] * k.x[i];
    }
    for (int t = pat.A.colptr[j]; t < pat.A.colptr[j + 1]; ++t) {
      qp.b[pat.A.rowind[t]] += qp.A[t] * k.x[j];
      qp.q[j] -= qp.A[t] * k.y[pat.A.rowind[t]];
    }
    for (int t = pat.G.colptr[j]; t < pat.G.colptr[j + 1]; ++t) {
      qp.h[pat.G.rowind[t]] += qp.G[t] * k.x[j];
      qp.q[j] -= qp.G[t] * k.z[pat.G.rowind[t]];
    }
  }
  double xpx = 0.0, qx = 0.0;
  for (int j = 0; j < n; ++j) {
    qp.q[j] -= Px[j];
    xpx += k.x[j] * Px[j];
  }
  for (int j = 0; j < n; ++j) qx += qp.q[j] * k.x[j];
  k.objective = 0.5 * xpx + qx;
  return k;
}

}  // namespace trajgen
