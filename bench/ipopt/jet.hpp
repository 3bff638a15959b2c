// A second-order forward-mode number: value, gradient and full Hessian with
// respect to K local variables. Small local elements of the geometric NLP
// (a segment: <= 12 variables; an obstacle term: 4) are written once as
// templates and evaluated on Jet<K> to get EXACT first and second
// derivatives, which are then assembled with the chain rule.
#pragma once
#include <cmath>

namespace trajgen::ipopt {

template <int K>
struct Jet {
  double v = 0;
  double g[K] = {};
  double h[K][K] = {};

  static Jet constant(double value) {
    Jet j;
    j.v = value;
    return j;
  }
  static Jet variable(double value, int index) {
    Jet j;
    j.v = value;
    j.g[index] = 1.0;
    return j;
  }
};

// f(a) with f0 = f(a.v), f1 = f'(a.v), f2 = f''(a.v).
template <int K>
Jet<K> apply_unary(const Jet<K>& a, double f0, double f1, double f2) {
  Jet<K> r;
  r.v = f0;
  for (int i = 0; i < K; ++i) r.g[i] = f1 * a.g[i];
  for (int i = 0; i < K; ++i)
    for (int j = 0; j < K; ++j) r.h[i][j] = f1 * a.h[i][j] + f2 * a.g[i] * a.g[j];
  return r;
}

// f(a, b) with its partial derivatives up to second order.
template <int K>
Jet<K> apply_binary(const Jet<K>& a, const Jet<K>& b, double f0, double fa, double fb,
                    double faa, double fab, double fbb) {
  Jet<K> r;
  r.v = f0;
  for (int i = 0; i < K; ++i) r.g[i] = fa * a.g[i] + fb * b.g[i];
  for (int i = 0; i < K; ++i)
    for (int j = 0; j < K; ++j)
      r.h[i][j] = fa * a.h[i][j] + fb * b.h[i][j] + faa * a.g[i] * a.g[j] +
                  fbb * b.g[i] * b.g[j] + fab * (a.g[i] * b.g[j] + b.g[i] * a.g[j]);
  return r;
}

template <int K>
Jet<K> operator+(const Jet<K>& a, const Jet<K>& b) {
  Jet<K> r = a;
  r.v += b.v;
  for (int i = 0; i < K; ++i) r.g[i] += b.g[i];
  for (int i = 0; i < K; ++i)
    for (int j = 0; j < K; ++j) r.h[i][j] += b.h[i][j];
  return r;
}
template <int K>
Jet<K> operator-(const Jet<K>& a, const Jet<K>& b) {
  Jet<K> r = a;
  r.v -= b.v;
  for (int i = 0; i < K; ++i) r.g[i] -= b.g[i];
  for (int i = 0; i < K; ++i)
    for (int j = 0; j < K; ++j) r.h[i][j] -= b.h[i][j];
  return r;
}
template <int K>
Jet<K> operator-(const Jet<K>& a) {
  return apply_unary(a, -a.v, -1.0, 0.0);
}
template <int K>
Jet<K> operator*(const Jet<K>& a, const Jet<K>& b) {
  return apply_binary(a, b, a.v * b.v, b.v, a.v, 0.0, 1.0, 0.0);
}
template <int K>
Jet<K> operator/(const Jet<K>& a, const Jet<K>& b) {
  const double ib = 1.0 / b.v;
  return apply_binary(a, b, a.v * ib, ib, -a.v * ib * ib, 0.0, -ib * ib, 2.0 * a.v * ib * ib * ib);
}
// Mixed with plain doubles (constants of the problem).
template <int K>
Jet<K> operator+(const Jet<K>& a, double c) {
  Jet<K> r = a;
  r.v += c;
  return r;
}
template <int K>
Jet<K> operator+(double c, const Jet<K>& a) { return a + c; }
template <int K>
Jet<K> operator-(const Jet<K>& a, double c) { return a + (-c); }
template <int K>
Jet<K> operator-(double c, const Jet<K>& a) { return (-a) + c; }
template <int K>
Jet<K> operator*(const Jet<K>& a, double c) { return apply_unary(a, a.v * c, c, 0.0); }
template <int K>
Jet<K> operator*(double c, const Jet<K>& a) { return a * c; }
template <int K>
Jet<K> operator/(const Jet<K>& a, double c) { return a * (1.0 / c); }
template <int K>
Jet<K> operator/(double c, const Jet<K>& a) {
  const double ia = 1.0 / a.v;
  return apply_unary(a, c * ia, -c * ia * ia, 2.0 * c * ia * ia * ia);
}

template <int K>
Jet<K> sqrt(const Jet<K>& a) {
  const double s = std::sqrt(a.v);
  return apply_unary(a, s, 0.5 / s, -0.25 / (s * a.v));
}
template <int K>
Jet<K> log(const Jet<K>& a) {
  return apply_unary(a, std::log(a.v), 1.0 / a.v, -1.0 / (a.v * a.v));
}
template <int K>
Jet<K> exp(const Jet<K>& a) {
  const double e = std::exp(a.v);
  return apply_unary(a, e, e, e);
}
template <int K>
Jet<K> sin(const Jet<K>& a) {
  const double s = std::sin(a.v);
  return apply_unary(a, s, std::cos(a.v), -s);
}
template <int K>
Jet<K> cos(const Jet<K>& a) {
  const double c = std::cos(a.v);
  return apply_unary(a, c, -std::sin(a.v), -c);
}
template <int K>
Jet<K> atan2(const Jet<K>& y, const Jet<K>& x) {
  const double r2 = x.v * x.v + y.v * y.v, r4 = r2 * r2;
  return apply_binary(y, x, std::atan2(y.v, x.v), x.v / r2, -y.v / r2,
                      -2.0 * x.v * y.v / r4, (y.v * y.v - x.v * x.v) / r4, 2.0 * x.v * y.v / r4);
}
// |a|^p for a constant p >= 2: twice differentiable everywhere, also at 0.
template <int K>
Jet<K> pow_abs(const Jet<K>& a, double p) {
  const double u = std::fabs(a.v), sign = a.v < 0 ? -1.0 : 1.0;
  const double um2 = std::pow(u, p - 2.0);  // pow(0, 0) = 1 for p = 2
  return apply_unary(a, um2 * u * u, p * um2 * u * sign, p * (p - 1.0) * um2);
}

// The same names for plain doubles, so element templates compile for both.
inline double pow_abs(double a, double p) { return std::pow(std::fabs(a), p); }

}  // namespace trajgen::ipopt
