// tg_solve_with on arbitrary bytes read as a scenario (runtime/*.c compiled
// with generated/<TG_FUZZ_SPEC>/*.c, ascent_n10 by default).
//
// Input layout (read from the front; missing bytes read as zero):
//   byte 0  mode: %3 == 0 raw doubles (NaN, Inf, huge, tiny, denormals all
//           appear), 1 valid-but-extreme magnitudes (edges of the bounds,
//           1e-300 ... 1e300 semi-axes, exponents 2 / 100, ...), 2 plausible
//           (values spread over the spec's box, obstacles near the path)
//   byte 1  flags: bits 0-1 cost_passes (0..2), bit 2 no second-order
//           correction, bit 6 obstacles = NULL, bit 7 bad obstacle count
//   byte 2  obstacle count (% (capacity + 1); with bit 7: capacity + 1, -1,
//           INT_MIN, INT_MAX)
//   then start (x y z v gamma psi), goal (x y z), reference (y z), and per
//   obstacle center[3] semi_axes[3] exponents[3], one byte moving (& 1),
//   speed heading path_angle: 8 bytes each in raw mode, 2 bytes each (a
//   16-bit code mapped into the field's range) otherwise.
//
// Findings (abort): a status outside 0..4 or info.status != the return
// value; an input the header calls bad (non-finite number, bad count, NULL
// obstacles) not answered with bad_input; and above all a "feasible" whose
// returned points the host verifier (generator/verify, from x, y, z, v
// alone, as `trajgen check` does) refutes.
#include <chrono>
#include <climits>
#include <cstdlib>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>
#include <fmt/format.h>
#include "host/runtime_abi.hpp"
#include "fuzz_common.hpp"
#include "spec/json_file.hpp"
#include "spec/scenario.hpp"
#include "spec/trajectory.hpp"
#include "verify/verifier.hpp"
extern "C" {
#include "tg_names.h" /* the spec's C names: tg_solve_with is <spec>_solve_with */
#include "tg_runtime.h"
}

namespace {

struct Reader {
  const uint8_t* p;
  size_t n;
  uint8_t byte() {
    if (n == 0) return 0;
    --n;
    return *p++;
  }
  uint16_t u16() { return static_cast<uint16_t>(byte() | (byte() << 8)); }
  double raw() {
    uint8_t b[8];
    for (auto& c : b) c = byte();
    double d;
    std::memcpy(&d, b, 8);
    return d;
  }
};

struct Range {
  double lo, hi;
};

constexpr double kPi = 3.141592653589793;

// Mode 2: uniform in [lo, hi].
double plausible(uint16_t c, Range r) { return r.lo + (r.hi - r.lo) * (c / 65535.0); }

// Mode 1: finite, mostly inside the field's valid range, at its edges or at
// extreme magnitudes. `positive` ranges (semi-axes, speed) also get 1e-300 ...
// 1e300.
double extreme(uint16_t c, Range r, bool positive) {
  const int kind = c >> 13;      // 0..7
  const int k = c & 0x1fff;      // 0..8191
  const double frac = (k & 0xff) / 255.0;
  const double tiny = std::pow(10.0, -static_cast<double>(1 + (k >> 8) % 16));  // 1e-1 ... 1e-16
  switch (kind) {
    case 0: return r.lo;
    case 1: return r.hi;
    case 2: return r.lo + tiny * (r.hi - r.lo);
    case 3: return r.hi - tiny * (r.hi - r.lo);
    case 4: return std::nextafter(k & 1 ? r.hi : r.lo, k & 2 ? INFINITY : -INFINITY);  // just outside/inside
    case 5:
      if (positive) return std::pow(10.0, -300.0 + 600.0 * (k / 8191.0));
      return (k & 1 ? -1.0 : 1.0) * std::pow(10.0, -300.0 + 600.0 * ((k >> 1) / 4095.0));
    case 6: return positive ? 4.9e-324 * (1 + (k & 0xff)) : (k & 1 ? -1.0 : 1.0) * 4.9e-324 * (1 + (k >> 1));
    default: return r.lo + (r.hi - r.lo) * frac;
  }
}

struct Fields {
  Reader& in;
  int mode;
  double value(Range plaus, Range valid, bool positive = false) {
    if (mode == 0) return in.raw();
    const uint16_t c = in.u16();
    return mode == 1 ? extreme(c, valid, positive) : plausible(c, plaus);
  }
};

const trajgen::Spec& the_spec() {
  static const trajgen::Spec s = [] {
    trajgen::Spec sp = trajgen::load_spec(TG_FUZZ_SPEC_PATH);
    if (sp.points != tg_points() || sp.obstacle_capacity != tg_obstacle_capacity())
      fuzz::fail(fmt::format("{} (N = {}, capacity {}) does not match the compiled runtime (N = {}, capacity {})",
                             TG_FUZZ_SPEC_PATH, sp.points, sp.obstacle_capacity, tg_points(),
                             tg_obstacle_capacity()));
    return sp;
  }();
  return s;
}

bool c_scenario_finite(const tg_scenario& sc, int n) {
  for (double d : sc.start) if (!std::isfinite(d)) return false;
  for (double d : sc.goal) if (!std::isfinite(d)) return false;
  for (double d : sc.reference) if (!std::isfinite(d)) return false;
  for (int j = 0; j < n; ++j) {
    const tg_obstacle& o = sc.obstacles[j];
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(o.center[k]) || !std::isfinite(o.semi_axes[k]) || !std::isfinite(o.exponents[k]) ||
          !std::isfinite(o.velocity[k]))
        return false;
  }
  return true;
}

// h_j - eps_s at P_i by logs of the differences and semi-axes, so that no
// quotient overflows (an overflow-safe second opinion on a clearance the
// verifier could not compute: it gives NaN when |d / a| overflows).
double clearance_margin_safe(const trajgen::Obstacle& o, const trajgen::TrajectoryPoint& p, double t,
                             double eps) {
  const auto c = o.center_at(t);
  const double q[3] = {p.x, p.y, p.z};
  long double term[3], largest = -INFINITY;
  for (int k = 0; k < 3; ++k) {
    const long double d = std::fabs(static_cast<long double>(q[k]) - c[k]);
    term[k] = d > 0 ? o.exponents[k] * (std::log(d) - std::log(static_cast<long double>(o.semi_axes[k])))
                    : -INFINITY;
    if (term[k] > largest) largest = term[k];
  }
  if (!(largest > -INFINITY)) return -INFINITY;
  long double sum = 0;
  for (long double e : term) sum += std::exp(e - largest);
  return static_cast<double>(largest + std::log(sum) - eps);
}

// Whether every refutation is a clearance the verifier computed as NaN and
// the overflow-safe recomputation finds clear (a verifier limitation, not a
// false claim: findings/runtime-denormal-semi-axis-verifier-nan).
bool only_verifier_nan(const trajgen::Spec& spec, const trajgen::Scenario& s, const trajgen::Trajectory& t,
                       const trajgen::VerifyReport& rep) {
  bool any = false;
  for (const auto& v : rep.violations) {
    if (trajgen::VerifyReport::is_original_control_check(v.check)) continue;
    if (v.check != "clearance" || std::isfinite(v.amount) || v.point < 0 || v.obstacle < 0 ||
        v.point >= static_cast<int>(rep.t.size()))
      return false;
    const double m = clearance_margin_safe(s.obstacles[v.obstacle], t.points[v.point], rep.t[v.point],
                                           spec.clearance);
    if (!(m >= -1e-6)) return false;
    any = true;
  }
  return any;
}

std::string describe(const trajgen::Scenario& s) {
  return trajgen::scenario_to_json(s).dump();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const trajgen::Spec& spec = the_spec();
  const auto& sb = spec.state_bounds;
  const int capacity = tg_obstacle_capacity();
  Reader in{data, size};
  const int mode = in.byte() % 3;
  const uint8_t flags = in.byte();
  const uint8_t count = in.byte();
  const bool bad_count = flags & 0x80;
  const bool null_obstacles = flags & 0x40;
  int n_host = count % (capacity + 1);
  int n_c = n_host;
  if (bad_count) {
    const int bad[] = {capacity + 1, -1, INT_MIN, INT_MAX};
    n_c = bad[count % 4];
    n_host = capacity + 1;  // the array really holds capacity + 1 obstacles
  }

  Fields f{in, mode};
  trajgen::Scenario s;
  s.x0 = f.value({-1, 20}, {sb.x.lo, sb.x.hi});
  s.y0 = f.value({-20, 20}, {sb.y.lo, sb.y.hi});
  s.z0 = f.value({0, 50}, {sb.z.lo, sb.z.hi});
  s.v0 = f.value({sb.v.lo, sb.v.hi}, {sb.v.lo, sb.v.hi});
  s.gamma0 = f.value({-0.5, 0.5}, {sb.gamma.lo, sb.gamma.hi});
  s.psi0 = f.value({-kPi, kPi}, {-kPi, kPi});
  s.xg = f.value({50, 110}, {sb.x.lo, sb.x.hi});
  s.yg = f.value({-40, 40}, {sb.y.lo, sb.y.hi});
  s.zg = f.value({0, 50}, {sb.z.lo, sb.z.hi});
  s.y_ref = f.value({-40, 40}, {sb.y.lo, sb.y.hi});
  s.z_ref = f.value({0, 50}, {sb.z.lo, sb.z.hi});
  for (int j = 0; j < n_host; ++j) {
    trajgen::Obstacle o;
    o.center[0] = f.value({0, 110}, {-1e6, 1e6});
    o.center[1] = f.value({-30, 30}, {-1e6, 1e6});
    o.center[2] = f.value({-10, 60}, {-1e6, 1e6});
    for (int k = 0; k < 3; ++k) {
      const double u = f.value({-1, 1.5}, {1e-300, 1e300}, true);
      o.semi_axes[k] = mode == 2 ? std::pow(10.0, u) : u;
    }
    for (int k = 0; k < 3; ++k) o.exponents[k] = f.value({2, 12}, {2, trajgen::kMaxObstacleExponent});
    o.moving = in.byte() & 1;
    o.speed = f.value({0, 5}, {0, 1e6}, true);
    o.heading = f.value({-kPi, kPi}, {-kPi, kPi});
    o.path_angle = f.value({-0.5, 0.5}, {-kPi / 2, kPi / 2});
    s.obstacles.push_back(o);
  }

  trajgen::CScenario c = trajgen::to_c_scenario(s);
  c.sc.n_obstacles = n_c;
  if (null_obstacles && n_c != 0) c.sc.obstacles = nullptr;

  static std::vector<double> ws(tg_workspace_size() / sizeof(double) + 1);
  tg_scp_settings set;
  tg_default_settings(&set);
  set.cost_passes = (flags & 3) % 3;
  if (flags & 4) set.second_order_correction = 0;

  std::vector<tg_point> pts(static_cast<size_t>(tg_points() + 2));
  tg_solve_info info{};
  info.status = -12345;
  const auto t0 = std::chrono::steady_clock::now();
  const int status = tg_solve_with(ws.data(), ws.size() * sizeof(double), &set, &c.sc, pts.data(), &info,
                                   nullptr, nullptr);

  const double solve_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  static const bool verbose = std::getenv("TG_FUZZ_VERBOSE") != nullptr;
  if (verbose)
    std::fprintf(stderr, "mode %d, %d obstacles: %s, %d SCP iterations, %d QP iterations, %.1f ms\n", mode, n_c,
                 tg_status_name(status), info.iterations, info.qp_iterations, 1e3 * solve_s);
  if (status < TG_STATUS_FEASIBLE || status > TG_STATUS_BAD_INPUT)
    fuzz::fail(fmt::format("tg_solve_with returned {} (not a status)", status));
  if (info.status != status)
    fuzz::fail(fmt::format("tg_solve_with returned {} but info.status = {}", status, info.status));

  const bool count_bad = n_c < 0 || n_c > capacity;
  const bool pointer_bad = c.sc.obstacles == nullptr && n_c > 0;
  if ((count_bad || pointer_bad) && status != TG_STATUS_BAD_INPUT)
    fuzz::fail(fmt::format("n_obstacles = {} (capacity {}), obstacles {}: status {}, not bad_input", n_c,
                           capacity, c.sc.obstacles ? "set" : "NULL", tg_status_name(status)));
  if (count_bad || pointer_bad) return 0;
  if (!c_scenario_finite(c.sc, n_c) && status != TG_STATUS_BAD_INPUT)
    fuzz::fail(fmt::format("a non-finite input got status {}, not bad_input (tg_runtime.h): {}",
                           tg_status_name(status), describe(s)));

  if (status != TG_STATUS_FEASIBLE) return 0;

  // The claim: check it independently from the returned points.
  trajgen::Trajectory t;
  t.status = tg_status_name(status);
  t.iterations = info.iterations;
  t.cost = info.cost;
  for (const tg_point& p : pts) t.points.push_back(trajgen::from_c_point(p));
  const auto t1 = std::chrono::steady_clock::now();
  const trajgen::VerifyReport rep = trajgen::verify_trajectory(spec, s, t);
  if (verbose)
    std::fprintf(stderr, "  verified in %.1f ms: %s\n",
                 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count(),
                 rep.geometric_feasible ? "claim holds" : "claim refuted");
  if (!rep.geometric_feasible && only_verifier_nan(spec, s, t, rep)) {
    static const bool strict = std::getenv("TG_FUZZ_STRICT_VERIFIER") != nullptr;
    if (strict) fuzz::fail("the verifier gives NaN clearance where the overflow-safe check finds the point clear: " +
                           describe(s));
    return 0;
  }
  if (!rep.geometric_feasible) {
    std::string why;
    int shown = 0;
    for (const auto& v : rep.violations) {
      if (trajgen::VerifyReport::is_original_control_check(v.check)) continue;
      if (shown++ < 8) why += fmt::format("\n  {} (P_{} obstacle {}): {} [by {:.3g}]", v.check, v.point, v.obstacle,
                                          v.detail, v.amount);
    }
    fuzz::fail(fmt::format("\"feasible\" refuted by the host verifier (max_violation reported {:.3g}, "
                           "cost_passes {}):{}\n scenario: {}",
                           info.max_violation, set.cost_passes, why, describe(s)));
  }
  return 0;
}
