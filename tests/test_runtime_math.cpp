// runtime/tg_math.h: the runtime's own exp, expm1, log, sin, cos, atan2,
// judged against glibc's (independent: a different algorithm, tables) in
// units in the last place, over the ranges the runtime uses and beyond, and
// on the special values of C99 Annex F.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <random>

extern "C" {
#include "tg_math.h"
}

namespace {

std::int64_t ordered_bits(double x) {
  std::int64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b < 0 ? std::numeric_limits<std::int64_t>::min() - b : b;
}

// Distance in representable doubles (0 when equal, incl. +-0 vs +-0).
double ulps(double got, double want) {
  if (std::isnan(got) || std::isnan(want)) return std::isnan(got) && std::isnan(want) ? 0.0 : 1e300;
  if (got == want) return 0.0;
  return std::fabs(static_cast<double>(ordered_bits(got) - ordered_bits(want)));
}

struct Worst {
  double ulp = 0.0;
  double at = 0.0, at2 = 0.0;
};

Worst sweep(const std::function<double(double)>& mine, const std::function<double(double)>& ref, double lo, double hi,
            int count, bool log_uniform, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Worst w;
  for (int i = 0; i < count; ++i) {
    const double x = log_uniform ? lo * std::pow(hi / lo, u(rng)) : lo + (hi - lo) * u(rng);
    const double d = ulps(mine(x), ref(x));
    if (d > w.ulp) w = {d, x, 0.0};
  }
  return w;
}

constexpr int kCount = 200000;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
const double kPi = std::acos(-1.0);

}  // namespace

TEST_CASE("tg_exp and tg_expm1 are within 2 ulp of glibc", "[runtime][math]") {
  const Worst a = sweep(tg_exp, [](double x) { return std::exp(x); }, -745.0, 709.7, kCount, false, 1);
  const Worst b = sweep(tg_exp, [](double x) { return std::exp(x); }, -1.0, 1.0, kCount, false, 2);
  const Worst c = sweep(tg_expm1, [](double x) { return std::expm1(x); }, -50.0, 50.0, kCount, false, 3);
  const Worst d = sweep(tg_expm1, [](double x) { return std::expm1(x); }, 1e-300, 0.5, kCount, true, 4);
  const Worst e = sweep([](double x) { return tg_expm1(-x); }, [](double x) { return std::expm1(-x); }, 1e-300, 0.5,
                        kCount, true, 5);
  INFO("exp " << a.ulp << " at " << a.at << ", near 0 " << b.ulp << " at " << b.at << "; expm1 " << c.ulp << " at "
              << c.at << ", small + " << d.ulp << " at " << d.at << ", small - " << e.ulp << " at " << e.at);
  CHECK(a.ulp <= 2.0);
  CHECK(b.ulp <= 2.0);
  CHECK(c.ulp <= 2.0);
  CHECK(d.ulp <= 2.0);
  CHECK(e.ulp <= 2.0);
  // subnormal results, both ends, special values
  for (double x : {-708.5, -720.0, -740.0, -745.0, 709.0, 709.78}) CHECK(ulps(tg_exp(x), std::exp(x)) <= 2.0);
  CHECK(tg_exp(0.0) == 1.0);
  CHECK(tg_exp(710.0) == kInf);
  CHECK(tg_exp(kInf) == kInf);
  CHECK(tg_exp(-kInf) == 0.0);
  CHECK(tg_exp(-746.0) == 0.0);
  CHECK(std::isnan(tg_exp(kNan)));
  CHECK(tg_expm1(0.0) == 0.0);
  CHECK(std::signbit(tg_expm1(-0.0)));
  CHECK(tg_expm1(-kInf) == -1.0);
  CHECK(tg_expm1(kInf) == kInf);
  CHECK(std::isnan(tg_expm1(kNan)));
}

TEST_CASE("tg_log is within 2 ulp of glibc", "[runtime][math]") {
  const Worst a = sweep(tg_log, [](double x) { return std::log(x); }, 1e-310, 1e308, kCount, true, 6);
  const Worst b = sweep(tg_log, [](double x) { return std::log(x); }, 0.5, 2.0, kCount, false, 7);
  const Worst c = sweep(tg_log, [](double x) { return std::log(x); }, 1.0 - 1e-6, 1.0 + 1e-6, kCount, false, 8);
  INFO("log " << a.ulp << " at " << a.at << ", [0.5, 2] " << b.ulp << " at " << b.at << ", near 1 " << c.ulp << " at "
              << c.at);
  CHECK(a.ulp <= 2.0);
  CHECK(b.ulp <= 2.0);
  CHECK(c.ulp <= 2.0);
  CHECK(tg_log(1.0) == 0.0);
  CHECK(tg_log(0.0) == -kInf);
  CHECK(tg_log(-0.0) == -kInf);
  CHECK(tg_log(kInf) == kInf);
  CHECK(std::isnan(tg_log(-1.0)));
  CHECK(std::isnan(tg_log(-kInf)));
  CHECK(std::isnan(tg_log(kNan)));
  CHECK(ulps(tg_log(std::numeric_limits<double>::denorm_min()), std::log(std::numeric_limits<double>::denorm_min())) <=
        2.0);
  CHECK(ulps(tg_log(std::numeric_limits<double>::max()), std::log(std::numeric_limits<double>::max())) <= 2.0);
}

TEST_CASE("tg_sin and tg_cos are within 2 ulp of glibc up to 1e6 rad", "[runtime][math]") {
  for (const auto& [lo, hi, seed] : {std::tuple{-kPi, kPi, 9u}, std::tuple{-100.0, 100.0, 10u},
                                     std::tuple{-1e6, 1e6, 11u}}) {
    const Worst s = sweep(tg_sin, [](double x) { return std::sin(x); }, lo, hi, kCount, false, seed);
    const Worst c = sweep(tg_cos, [](double x) { return std::cos(x); }, lo, hi, kCount, false, seed + 100);
    INFO("[" << lo << ", " << hi << "]: sin " << s.ulp << " at " << s.at << ", cos " << c.ulp << " at " << c.at);
    CHECK(s.ulp <= 2.0);
    CHECK(c.ulp <= 2.0);
  }
  const Worst tiny = sweep(tg_sin, [](double x) { return std::sin(x); }, 1e-300, 1e-3, kCount, true, 12);
  INFO("sin small " << tiny.ulp << " at " << tiny.at);
  CHECK(tiny.ulp <= 2.0);
  // near the zeros, where the reduction's precision shows
  for (int k = -20; k <= 20; ++k) {
    const double x = k * (kPi / 2.0);
    INFO("k = " << k);
    CHECK(ulps(tg_sin(x), std::sin(x)) <= 2.0);
    CHECK(ulps(tg_cos(x), std::cos(x)) <= 2.0);
  }
  CHECK(tg_sin(0.0) == 0.0);
  CHECK(std::signbit(tg_sin(-0.0)));
  CHECK(tg_cos(0.0) == 1.0);
  for (double bad : {kInf, -kInf, kNan, 1.1e6, -1e7}) {
    CHECK(std::isnan(tg_sin(bad)));
    CHECK(std::isnan(tg_cos(bad)));
  }
}

TEST_CASE("tg_atan2 is within 2 ulp of glibc, signed zeros and infinities as C99", "[runtime][math]") {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0), e(-30.0, 30.0);
  double worst = 0.0, wy = 0.0, wx = 0.0;
  for (int i = 0; i < kCount; ++i) {
    const double y = u(rng) * std::pow(10.0, e(rng)), x = u(rng) * std::pow(10.0, e(rng));
    const double d = ulps(tg_atan2(y, x), std::atan2(y, x));
    if (d > worst) worst = d, wy = y, wx = x;
  }
  for (int i = 0; i < kCount; ++i) {  // ratios near the reduction's breakpoints
    const double x = 1.0 + u(rng), y = x * (0.5 + 0.5 * u(rng));
    const double d = ulps(tg_atan2(y, x), std::atan2(y, x));
    if (d > worst) worst = d, wy = y, wx = x;
  }
  INFO("atan2 " << worst << " at (" << wy << ", " << wx << ")");
  CHECK(worst <= 2.0);
  const double specials[] = {0.0, -0.0, 1.0, -1.0, 1e-310, -1e-310, 1e308, -1e308, kInf, -kInf};
  for (double y : specials)
    for (double x : specials) {
      INFO("atan2(" << y << ", " << x << ")");
      CHECK(ulps(tg_atan2(y, x), std::atan2(y, x)) <= 1.0);
    }
  CHECK(std::isnan(tg_atan2(kNan, 1.0)));
  CHECK(std::isnan(tg_atan2(1.0, kNan)));
}

TEST_CASE("tg_wrap_angle maps to (-pi, pi] by whole turns", "[runtime][math]") {
  CHECK(tg_wrap_angle(kPi) == kPi);
  CHECK(tg_wrap_angle(-kPi) == kPi);
  CHECK(tg_wrap_angle(0.5) == 0.5);
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-1e4, 1e4);
  for (int i = 0; i < 10000; ++i) {
    const double a = u(rng), w = tg_wrap_angle(a);
    REQUIRE(w > -kPi);
    REQUIRE(w <= kPi);
    const double turns = (a - w) / (2.0 * kPi);
    REQUIRE(std::fabs(turns - std::round(turns)) < 1e-9);
  }
  CHECK(std::isnan(tg_wrap_angle(kNan)));
  CHECK(std::isnan(tg_wrap_angle(kInf)));
}
