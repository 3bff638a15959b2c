// PCHIP (runtime/tg_pchip.h): hand-computed cases, monotone data stays
// monotone, flat stays flat, the knots are reproduced, bad input is refused,
// and the C code agrees with a second implementation written here from the
// formulas (Fritsch-Carlson / Fritsch-Butland, SciPy's end rule).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "tg_pchip.h"

namespace {

struct Interp {
  double value, slope;
};

Interp eval(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& d, double t) {
  Interp r{-999.0, -999.0};
  const int status = tg_pchip_eval(static_cast<int>(x.size()), x.data(), y.data(), d.data(), t, &r.value, &r.slope);
  if (status != TG_PCHIP_OK) FAIL("tg_pchip_eval: status " << status);
  return r;
}

std::vector<double> slopes(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> d(x.size(), -999.0);
  REQUIRE(tg_pchip_slopes(static_cast<int>(x.size()), x.data(), y.data(), d.data()) == TG_PCHIP_OK);
  return d;
}

// The second implementation: the formulas as written in the papers, with
// std::copysign-free sign tests and the Hermite basis functions spelt out.
namespace reference {

int sgn(double v) { return (v > 0) - (v < 0); }

std::vector<double> slopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> h(n - 1), m(n - 1), d(n);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = x[k + 1] - x[k];
    m[k] = (y[k + 1] - y[k]) / h[k];
  }
  if (n == 2) return {m[0], m[0]};
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (m[k - 1] == 0 || m[k] == 0 || sgn(m[k - 1]) != sgn(m[k])) {
      d[k] = 0;
    } else {
      // 1/d = (w1/m_{k-1} + w2/m_k) / (w1 + w2), w1 = 2h_k + h_{k-1}, w2 = h_k + 2h_{k-1}.
      const double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
      d[k] = 1.0 / ((w1 / m[k - 1] + w2 / m[k]) / (w1 + w2));
    }
  }
  auto edge = [](double h0, double h1, double m0, double m1) {
    double e = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
    if (sgn(e) != sgn(m0)) e = 0;
    else if (sgn(m0) != sgn(m1) && std::fabs(e) > 3 * std::fabs(m0)) e = 3 * m0;
    return e;
  };
  d[0] = edge(h[0], h[1], m[0], m[1]);
  d[n - 1] = edge(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
  return d;
}

double value(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& d, double t) {
  std::size_t k = 0;
  while (k + 2 < x.size() && t >= x[k + 1]) ++k;
  const double h = x[k + 1] - x[k], s = (t - x[k]) / h;
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
  const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
  return h00 * y[k] + h10 * h * d[k] + h01 * y[k + 1] + h11 * h * d[k + 1];
}

}  // namespace reference

}  // namespace

TEST_CASE("pchip: hand-computed slopes and values", "[runtime][pchip]") {
  SECTION("three knots, secants 2 and 1/2") {
    // x = 0, 1, 3; y = 0, 2, 3: h = 1, 2; m = 2, 0.5.
    // d1: w1 = 2*2 + 1 = 5, w2 = 2 + 2*1 = 4; 9/d1 = 5/2 + 4/0.5 = 10.5, d1 = 6/7.
    // d0 = ((2*1 + 2)*2 - 1*0.5)/3 = 2.5 (same sign as m0, secants agree: kept).
    // d2 = ((2*2 + 1)*0.5 - 2*2)/3 = -0.5: sign differs from m = 0.5, so 0.
    const std::vector<double> x{0, 1, 3}, y{0, 2, 3};
    const auto d = slopes(x, y);
    CHECK(d[0] == Approx(2.5).epsilon(1e-15));
    CHECK(d[1] == Approx(6.0 / 7).epsilon(1e-15));
    CHECK(d[2] == 0.0);
    // t = 0.5: s = 0.5, y = 0 + s^2(3-2s)*2 + h s(1-s)((1-s) d0 - s d1)
    //        = 0.5 + 0.25 (1.25 - 3/7) = 1 + 23/112 ... = 135/112.
    CHECK(eval(x, y, d, 0.5).value == Approx(135.0 / 112).epsilon(1e-15));
    // t = 2: s = 0.5, h = 2: 2 + 0.5*1 + 2*0.25*(0.5*6/7 - 0) = 19/7;
    // slope 6 s (1-s) dy / h + (1-s)(1-3s) d1 + s(3s-2) d2 = 0.75 - 3/14 = 15/28.
    const Interp at2 = eval(x, y, d, 2.0);
    CHECK(at2.value == Approx(19.0 / 7).epsilon(1e-15));
    CHECK(at2.slope == Approx(15.0 / 28).epsilon(1e-15));
    // The knots themselves, and their slopes.
    CHECK(eval(x, y, d, 1.0).value == 2.0);
    CHECK(eval(x, y, d, 1.0).slope == Approx(6.0 / 7).epsilon(1e-15));
    CHECK(eval(x, y, d, 0.0).slope == Approx(2.5).epsilon(1e-15));
    // Outside: clamped to the end value, slope 0.
    CHECK(eval(x, y, d, -1.0).value == 0.0);
    CHECK(eval(x, y, d, -1.0).slope == 0.0);
    CHECK(eval(x, y, d, 7.0).value == 3.0);
    CHECK(eval(x, y, d, 7.0).slope == 0.0);
  }
  SECTION("a zigzag: secants 1, -1, 1 give 0 inside, 2 at the ends") {
    // d0 = ((2+1)*1 - 1*(-1))/2 = 2: same sign as m0; |2| <= 3|m0|: kept. Same at the end.
    const std::vector<double> x{0, 1, 2, 3}, y{0, 1, 0, 1};
    const auto d = slopes(x, y);
    CHECK(d[0] == 2.0);
    CHECK(d[1] == 0.0);
    CHECK(d[2] == 0.0);
    CHECK(d[3] == 2.0);
    // t = 1.5: 1 + 0.5*(-1) + 1*0.25*(0.5*0 - 0.5*0) = 0.5
    CHECK(eval(x, y, d, 1.5).value == 0.5);
    // t = 0.5: 0 + 0.5*1 + 0.25*(0.5*2 - 0) = 0.75
    CHECK(eval(x, y, d, 0.5).value == 0.75);
  }
  SECTION("the end rule's limit of 3 times the end secant") {
    // x = 0, 1, 2; y = 0, 1, -9: m = 1, -10. d0 = (3*1 + 10)/2 = 6.5 > 3*1, secants
    // differ in sign: d0 = 3. d1 = 0. d2 = (3*(-10) - 1)/2 = -15.5: kept (< 30).
    const std::vector<double> x{0, 1, 2}, y{0, 1, -9};
    const auto d = slopes(x, y);
    CHECK(d[0] == 3.0);
    CHECK(d[1] == 0.0);
    CHECK(d[2] == -15.5);
  }
  SECTION("two knots: the straight line") {
    const std::vector<double> x{1, 3}, y{2, 6};
    const auto d = slopes(x, y);
    CHECK(d[0] == 2.0);
    CHECK(d[1] == 2.0);
    CHECK(eval(x, y, d, 2.0).value == 4.0);
    CHECK(eval(x, y, d, 2.0).slope == 2.0);
  }
}

TEST_CASE("pchip: a flat segment stays flat, no overshoot beside it", "[runtime][pchip]") {
  const std::vector<double> x{0, 1, 2, 3, 4}, y{0, 1, 1, 1, 2};
  const auto d = slopes(x, y);
  CHECK(d[1] == 0.0);
  CHECK(d[2] == 0.0);
  CHECK(d[3] == 0.0);
  double prev = -1.0;
  for (int k = 0; k <= 4000; ++k) {
    const double t = 4.0 * k / 4000;
    const Interp r = eval(x, y, d, t);
    if (t >= 1.0 && t <= 3.0) CHECK(r.value == 1.0);
    CHECK(r.value >= prev);
    CHECK(r.value >= 0.0);
    CHECK(r.value <= 2.0);
    prev = r.value;
  }
}

TEST_CASE("pchip: monotone data gives a monotone interpolant (1000 random cases)", "[runtime][pchip]") {
  std::mt19937_64 rng(20261221);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> count(2, 40);
  int flats = 0;
  for (int c = 0; c < 1000; ++c) {
    const int n = count(rng);
    const bool down = c % 2 == 1;
    std::vector<double> x(n), y(n);
    x[0] = -10 + 20 * unit(rng);
    y[0] = -5 + 10 * unit(rng);
    for (int k = 1; k < n; ++k) {
      // Gaps over six decades; one secant in five flat; steps over four decades.
      x[k] = x[k - 1] + std::pow(10.0, -3 + 6 * unit(rng));
      const double step = unit(rng) < 0.2 ? 0.0 : std::pow(10.0, -2 + 4 * unit(rng));
      flats += step == 0.0;
      y[k] = y[k - 1] + (down ? -step : step);
    }
    const auto d = slopes(x, y);
    // Counted, not CHECKed one by one: 2 million evaluations.
    int outside = 0, backwards = 0, wrong_slope = 0;
    for (int k = 0; k + 1 < n; ++k) {
      const double lo = std::min(y[k], y[k + 1]), hi = std::max(y[k], y[k + 1]);
      const double slack = 1e-13 * (1 + std::fabs(lo) + std::fabs(hi));
      double prev = y[k];
      for (int j = 0; j <= 50; ++j) {
        const double t = x[k] + (x[k + 1] - x[k]) * j / 50;
        const Interp r = eval(x, y, d, t);
        // Within the interval's data range (rounding allowed), monotone, slope of the data's sign.
        outside += r.value < lo - slack || r.value > hi + slack;
        backwards += (down ? prev - r.value : r.value - prev) < -slack;
        wrong_slope += (down ? -r.slope : r.slope) < -1e-9 * (1 + std::fabs(r.slope));
        prev = r.value;
      }
    }
    INFO("case " << c << ", n = " << n);
    CHECK(outside == 0);
    CHECK(backwards == 0);
    CHECK(wrong_slope == 0);
  }
  CHECK(flats > 1000);  // the flat branch was exercised
}

TEST_CASE("pchip: data from a cubic is reproduced at the knots, and converges between them", "[runtime][pchip]") {
  const auto f = [](double t) { return 0.5 * t * t * t + t + 2.0; };  // monotone increasing
  double err_prev = 0.0;
  for (int n : {11, 21, 41, 81}) {
    std::vector<double> x(n), y(n);
    for (int k = 0; k < n; ++k) {
      x[k] = -2.0 + 4.0 * k / (n - 1);
      y[k] = f(x[k]);
    }
    const auto d = slopes(x, y);
    for (int k = 0; k < n; ++k) CHECK(eval(x, y, d, x[k]).value == y[k]);  // exactly, the last knot too
    CHECK(eval(x, y, d, x[n - 1]).slope == d[n - 1]);
    double err = 0.0;
    for (int j = 0; j <= 1000; ++j) {
      const double t = -2.0 + 4.0 * j / 1000;
      err = std::max(err, std::fabs(eval(x, y, d, t).value - f(t)));
    }
    INFO("n = " << n << ": max error " << err);
    CHECK(err < 0.05);
    if (err_prev > 0) CHECK(err < err_prev / 3.5);  // O(h^2) or better: halving h gains > 3.5
    err_prev = err;
  }
}

TEST_CASE("pchip: agrees with the reference implementation on random data", "[runtime][pchip]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> count(2, 30);
  for (int c = 0; c < 500; ++c) {
    const int n = count(rng);
    std::vector<double> x(n), y(n);
    x[0] = unit(rng);
    for (int k = 0; k < n; ++k) {
      if (k > 0) x[k] = x[k - 1] + 0.01 + unit(rng);
      // Not monotone: every branch of the slope rules, some repeated values.
      y[k] = unit(rng) < 0.1 && k > 0 ? y[k - 1] : -3 + 6 * unit(rng);
    }
    const auto d = slopes(x, y);
    const auto dr = reference::slopes(x, y);
    INFO("case " << c);
    for (int k = 0; k < n; ++k) CHECK(d[k] == Approx(dr[k]).epsilon(1e-12).margin(1e-12));
    for (int j = 0; j <= 200; ++j) {
      const double t = x[0] + (x[n - 1] - x[0]) * j / 200;
      CHECK(eval(x, y, d, t).value == Approx(reference::value(x, y, dr, t)).epsilon(1e-12).margin(1e-12));
    }
  }
}

TEST_CASE("pchip: bad input is refused with its status", "[runtime][pchip]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  double d[4] = {7, 7, 7, 7}, v = 7, s = 7;
  const double x[] = {0, 1, 2, 3}, y[] = {0, 1, 4, 9};
  CHECK(tg_pchip_slopes(1, x, y, d) == TG_PCHIP_TOO_FEW);
  CHECK(tg_pchip_slopes(0, x, y, d) == TG_PCHIP_TOO_FEW);
  CHECK(tg_pchip_slopes(-5, x, y, d) == TG_PCHIP_TOO_FEW);
  CHECK(tg_pchip_eval(1, x, y, d, 0.5, &v, &s) == TG_PCHIP_TOO_FEW);
  const double x_equal[] = {0, 1, 1, 3}, x_down[] = {0, 2, 1, 3};
  CHECK(tg_pchip_slopes(4, x_equal, y, d) == TG_PCHIP_NOT_INCREASING);
  CHECK(tg_pchip_slopes(4, x_down, y, d) == TG_PCHIP_NOT_INCREASING);
  CHECK(tg_pchip_eval(4, x_down, y, d, 0.5, &v, &s) == TG_PCHIP_NOT_INCREASING);
  for (double bad : {nan, inf, -inf}) {
    INFO(bad);
    double xb[] = {0, 1, 2, 3}, yb[] = {0, 1, 4, 9};
    xb[2] = bad;
    CHECK(tg_pchip_slopes(4, xb, y, d) == TG_PCHIP_NONFINITE);
    yb[1] = bad;
    CHECK(tg_pchip_slopes(4, x, yb, d) == TG_PCHIP_NONFINITE);
    CHECK(tg_pchip_eval(4, x, yb, d, 0.5, &v, &s) == TG_PCHIP_NONFINITE);
  }
  // Refused before any slope was computed: d untouched; nothing written by eval.
  CHECK((d[0] == 7 && d[1] == 7 && d[2] == 7 && d[3] == 7));
  CHECK((v == 7 && s == 7));
  REQUIRE(tg_pchip_slopes(4, x, y, d) == TG_PCHIP_OK);
  CHECK(tg_pchip_eval(4, x, y, d, nan, &v, &s) == TG_PCHIP_NONFINITE);
  double d_bad[] = {0, nan, 0, 0};
  CHECK(tg_pchip_eval(4, x, y, d_bad, 0.5, &v, &s) == TG_PCHIP_NONFINITE);
  CHECK((v == 7 && s == 7));
  // A secant that overflows (1e300 over 1e-300): refused, slopes zero-filled.
  const double xo[] = {0, 1e-300, 1}, yo[] = {0, 1e300, 0};
  double dof[3] = {7, 7, 7};
  CHECK(tg_pchip_slopes(3, xo, yo, dof) == TG_PCHIP_NONFINITE);
  CHECK((dof[0] == 0 && dof[1] == 0 && dof[2] == 0));
  // The slope output is optional.
  CHECK(tg_pchip_eval(4, x, y, d, 1.5, &v, nullptr) == TG_PCHIP_OK);
}
