#include "ipopt/geometric_nlp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace trajgen::ipopt {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kIpoptInf = 1e20;  // Ipopt reads |bound| >= 1e19 as none

template <int K>
bool jet_finite(const Jet<K>& j) {
  if (!std::isfinite(j.v)) return false;
  for (int a = 0; a < K; ++a) {
    if (!std::isfinite(j.g[a])) return false;
    for (int b = 0; b < K; ++b)
      if (!std::isfinite(j.h[a][b])) return false;
  }
  return true;
}

// f(u(l)) for f a Jet<4> in u = (x, y, z, t) at u(l)'s values and u_k Jets
// in the locals l: the chain rule to second order.
template <int K>
Jet<K> compose(const Jet<4>& f, const Jet<K> (&u)[4]) {
  Jet<K> r;
  r.v = f.v;
  for (int k = 0; k < 4; ++k) {
    if (f.g[k] == 0.0) continue;
    for (int a = 0; a < K; ++a) r.g[a] += f.g[k] * u[k].g[a];
    for (int a = 0; a < K; ++a)
      for (int b = 0; b < K; ++b) r.h[a][b] += f.g[k] * u[k].h[a][b];
  }
  for (int k = 0; k < 4; ++k)
    for (int l = 0; l < 4; ++l) {
      if (f.h[k][l] == 0.0) continue;
      for (int a = 0; a < K; ++a)
        for (int b = 0; b < K; ++b) r.h[a][b] += f.h[k][l] * u[k].g[a] * u[l].g[b];
    }
  return r;
}
}  // namespace

GeometricNlp::GeometricNlp(const Spec& spec, const Scenario& scenario, const NlpOptions& options)
    : n_points_(spec.points), spec_(spec), scenario_(scenario), options_(options) {
  for (double tau : options_.sample_fractions)
    if (!(tau > 0.0 && tau < 1.0))
      throw std::invalid_argument("NlpOptions::sample_fractions: each must be in (0, 1)");
  for (const ExtraSample& e : options_.extra_samples)
    if (!(e.tau > 0.0 && e.tau < 1.0) || e.segment < 1 || e.segment > n_points_ + 1 || e.obstacle < 0 ||
        e.obstacle >= static_cast<int>(scenario.obstacles.size()))
      throw std::invalid_argument("NlpOptions::extra_samples: segment, tau or obstacle out of range");
  const Vehicle& v = spec.vehicle;
  constants_ = {v.mass, v.air_density, v.wing_area, v.gravity, v.cd0, v.cl_alpha,
                spec.control_bounds.alpha.hi, spec.control_bounds.bank.hi,
                spec.control_bounds.thrust.hi, spec.turn_margin, v.induced_drag_factor()};
  for (const Obstacle& o : scenario.obstacles) {
    ObstacleConstants c{};
    const auto vel = o.velocity();
    for (int k = 0; k < 3; ++k) {
      c.center[k] = o.center[k];
      c.velocity[k] = o.moving ? vel[k] : 0.0;
      c.semi_axes[k] = o.semi_axes[k];
      c.exponents[k] = o.exponents[k];
    }
    obstacles_.push_back(c);
    moving_.push_back(o.moving);
  }
  segments_.resize(static_cast<size_t>(n_points_ + 1));
  obstacle_terms_.resize(static_cast<size_t>(n_points_ * obstacles()));
  sample_elements_.resize(static_cast<size_t>(n_points_ + 1));
  start_ = starting_point();
  build_structure();
}

std::vector<double> GeometricNlp::with_times(const std::vector<double>& geometric) const {
  const int n = n_points_;
  if (geometric.size() != static_cast<size_t>(4 * n))
    throw std::invalid_argument("GeometricNlp::with_times: expected 4N geometric unknowns");
  std::vector<double> w(geometric);
  w.resize(static_cast<size_t>(variables()));
  double t = 0, px = scenario_.x0, py = scenario_.y0, pz = scenario_.z0, pv = scenario_.v0;
  for (int i = 1; i <= n; ++i) {
    const double* p = &geometric[static_cast<size_t>(4 * (i - 1))];
    const double ds = std::sqrt((p[0] - px) * (p[0] - px) + (p[1] - py) * (p[1] - py) + (p[2] - pz) * (p[2] - pz));
    t += 2.0 * ds / (pv + p[3]);  // Eq. 13
    w[static_cast<size_t>(time_variable(i))] = t;
    px = p[0], py = p[1], pz = p[2], pv = p[3];
  }
  return w;
}

std::vector<double> GeometricNlp::starting_point() const {
  std::vector<double> w(static_cast<size_t>(geometric_variables()));
  const double start[3] = {scenario_.x0, scenario_.y0, scenario_.z0};
  const double goal[3] = {scenario_.xg, scenario_.yg, scenario_.zg};
  for (int i = 1; i <= n_points_; ++i) {
    const double s = static_cast<double>(i) / (n_points_ + 1);
    for (int k = 0; k < 3; ++k) w[static_cast<size_t>(4 * (i - 1) + k)] = start[k] + s * (goal[k] - start[k]);
    w[static_cast<size_t>(4 * (i - 1) + 3)] = spec_.state_bounds.v.lo;
  }
  return with_times(w);
}

void GeometricNlp::set_start(const std::vector<double>& w) {
  if (w.size() == static_cast<size_t>(geometric_variables()))
    start_ = with_times(w);
  else if (w.size() == static_cast<size_t>(variables()))
    start_ = w;
  else
    throw std::invalid_argument("GeometricNlp::set_start: expected 4N or 5N unknowns");
}

std::vector<double> GeometricNlp::times() const {
  std::vector<double> t(static_cast<size_t>(n_points_ + 1), 0.0);
  for (int i = 1; i <= n_points_; ++i) t[static_cast<size_t>(i)] = w_[static_cast<size_t>(time_variable(i))];
  return t;
}

// Builds the Jet inputs of segment `segment` (1..N+1) and evaluates it.
// Each unknown gets one local slot; the goal's speed v_{N+1} is the same
// slot as v_N, so its derivatives add up where they belong.
void GeometricNlp::evaluate_segment_element(int segment, const double* w, SegmentElement& e) const {
  const int n = n_points_;
  e.locals = 0;
  auto variable = [&](int global) {
    for (int l = 0; l < e.locals; ++l)
      if (e.global[l] == global) return SegmentJet::variable(w[global], l);
    e.global[e.locals] = global;
    return SegmentJet::variable(w[global], e.locals++);
  };
  // Coordinate k (0..2 position, 3 speed) of point p (0..N+1).
  auto coordinate = [&](int p, int k) {
    if (p >= 1 && p <= n) return variable(4 * (p - 1) + k);
    if (p == n + 1 && k == 3) return variable(4 * (n - 1) + 3);
    if (p == 0) {
      const double s[4] = {scenario_.x0, scenario_.y0, scenario_.z0, scenario_.v0};
      return SegmentJet::constant(s[k]);
    }
    const double g[4] = {scenario_.xg, scenario_.yg, scenario_.zg, 0.0};  // k < 3 here
    return SegmentJet::constant(g[k]);
  };
  SegmentInput<SegmentJet> in;
  in.has_before = segment >= 2;
  in.gamma0 = scenario_.gamma0;
  in.psi0 = scenario_.psi0;
  if (in.has_before)
    for (int k = 0; k < 3; ++k) in.before[k] = coordinate(segment - 2, k);
  for (int k = 0; k < 3; ++k) in.from[k] = coordinate(segment - 1, k);
  in.v_from = coordinate(segment - 1, 3);
  for (int k = 0; k < 3; ++k) in.to[k] = coordinate(segment, k);
  in.v_to = coordinate(segment, 3);
  e.out = evaluate_segment(in, constants_);
}

// The sample rows of segment i (1..N+1) at w.
void GeometricNlp::evaluate_samples(int segment, const double* w, SampleElement& e) const {
  const int n = n_points_;
  const int begin = sample_begin_[static_cast<size_t>(segment - 1)];
  const int end = sample_begin_[static_cast<size_t>(segment)];
  e.h.resize(static_cast<size_t>(end - begin));
  e.locals = 0;
  auto variable = [&](int global, bool position) {
    for (int l = 0; l < e.locals; ++l)
      if (e.global[l] == global) return SampleJet::variable(w[global], l);
    e.global[e.locals] = global;
    e.position[e.locals] = position;
    return SampleJet::variable(w[global], e.locals++);
  };
  auto coordinate = [&](int p, int k) {
    if (p >= 1 && p <= n) return variable(4 * (p - 1) + k, k < 3);
    if (p == n + 1 && k == 3) return variable(4 * (n - 1) + 3, false);
    if (p == 0) {
      const double s[4] = {scenario_.x0, scenario_.y0, scenario_.z0, scenario_.v0};
      return SampleJet::constant(s[k]);
    }
    const double g[4] = {scenario_.xg, scenario_.yg, scenario_.zg, 0.0};  // k < 3 here
    return SampleJet::constant(g[k]);
  };
  SampleJet from[3], to[3];
  for (int k = 0; k < 3; ++k) from[k] = coordinate(segment - 1, k);
  const SampleJet v_from = coordinate(segment - 1, 3);
  for (int k = 0; k < 3; ++k) to[k] = coordinate(segment, k);
  const SampleJet v_to = coordinate(segment, 3);
  const SampleJet t_from = segment >= 2 ? variable(time_variable(segment - 1), false) : SampleJet::constant(0.0);
  double last_tau = -1;
  SampleOutput<SampleJet> at{};
  for (int r = begin; r < end; ++r) {
    const SampleRow& row = sample_rows_[static_cast<size_t>(r)];
    if (row.tau != last_tau) {  // rows of one fraction are consecutive
      at = evaluate_sample(from, to, v_from, v_to, t_from, row.tau);
      last_tau = row.tau;
    }
    // h in (x, y, z, t) exactly, then the chain rule into the locals.
    const ObstacleJet x = ObstacleJet::variable(at.position[0].v, 0), y = ObstacleJet::variable(at.position[1].v, 1),
                      z = ObstacleJet::variable(at.position[2].v, 2), t = ObstacleJet::variable(at.time.v, 3);
    const ObstacleJet h = evaluate_obstacle(x, y, z, t, obstacles_[static_cast<size_t>(row.obstacle)]).clearance;
    const SampleJet u[4] = {at.position[0], at.position[1], at.position[2], at.time};
    e.h[static_cast<size_t>(r - begin)] = compose(h, u);
  }
}

void GeometricNlp::build_structure() {
  const int n = n_points_, nv = variables();
  const double accel_span = spec_.control_bounds.thrust.hi / spec_.vehicle.mass;
  const double eps_c = spec_.turn_margin;
  const int kinds = segment_kinds();
  for (int i = 1; i <= n + 1; ++i) {
    const double lo[10] = {spec_.state_bounds.gamma.lo, 0.0, eps_c, -kInf, -eps_c, 0.0, -kInf, eps_c, -kInf, -eps_c};
    const double hi[10] = {spec_.state_bounds.gamma.hi, accel_span, kInf, 0.0, eps_c, kInf, 0.0, kInf, 0.0, eps_c};
    for (int k = 0; k < kinds; ++k) {
      row_lower_.push_back(lo[k]);
      row_upper_.push_back(hi[k]);
    }
  }
  for (int i = 1; i <= 2 * n; ++i) {  // spacing, then time equalities
    row_lower_.push_back(0.0);
    row_upper_.push_back(0.0);
  }
  for (int i = 1; i <= n; ++i)
    for (int j = 0; j < obstacles(); ++j) {
      row_lower_.push_back(clearance_level(scenario_.obstacles[static_cast<size_t>(j)], spec_.clearance,
                                           spec_.standoff));
      row_upper_.push_back(kInf);
    }
  // Sample rows: segment by segment, fraction by fraction, obstacle by
  // obstacle; then the goal at t_{N+1} against each moving obstacle.
  sample_begin_.assign(static_cast<size_t>(n + 2), 0);
  for (int i = 1; i <= n + 1; ++i) {
    sample_begin_[static_cast<size_t>(i - 1)] = static_cast<int>(sample_rows_.size());
    auto add = [&](double tau, int j) {
      sample_rows_.push_back({i, tau, j, static_cast<int>(row_lower_.size())});
      row_lower_.push_back(clearance_level(scenario_.obstacles[static_cast<size_t>(j)], spec_.clearance,
                                           spec_.standoff) + options_.sample_margin);
      row_upper_.push_back(kInf);
    };
    for (double tau : options_.sample_fractions)
      for (int j = 0; j < obstacles(); ++j) add(tau, j);
    if (i == n + 1 && !options_.sample_fractions.empty())
      for (int j = 0; j < obstacles(); ++j)
        if (moving_[static_cast<size_t>(j)]) add(1.0, j);
    for (const ExtraSample& e : options_.extra_samples)
      if (e.segment == i) add(e.tau, e.obstacle);
  }
  sample_begin_[static_cast<size_t>(n + 1)] = static_cast<int>(sample_rows_.size());

  // The local-to-global maps do not depend on the values: take them from
  // the elements evaluated once at the start, so the pattern is exactly the
  // order jacobian_values writes.
  for (int i = 1; i <= n + 1; ++i) {
    evaluate_segment_element(i, start_.data(), segments_[static_cast<size_t>(i - 1)]);
    evaluate_samples(i, start_.data(), sample_elements_[static_cast<size_t>(i - 1)]);
  }
  auto entry = [&](int row, int col) {
    jac_rows_.push_back(row);
    jac_cols_.push_back(col);
  };
  for (int i = 1; i <= n + 1; ++i) {
    const SegmentElement& e = segments_[static_cast<size_t>(i - 1)];
    for (int k = 0; k < kinds; ++k)
      for (int l = 0; l < e.locals; ++l) entry(segment_row(i, k), e.global[l]);
  }
  for (int i = 1; i <= n; ++i) {  // spacing row i lives in segment element i + 1
    const SegmentElement& e = segments_[static_cast<size_t>(i)];
    for (int l = 0; l < e.locals; ++l) entry(spacing_row(i), e.global[l]);
  }
  for (int i = 1; i <= n; ++i) {  // t_i - t_{i-1} - delta t_i
    entry(time_row(i), time_variable(i));
    if (i >= 2) entry(time_row(i), time_variable(i - 1));
    const SegmentElement& e = segments_[static_cast<size_t>(i - 1)];
    for (int l = 0; l < e.locals; ++l) entry(time_row(i), e.global[l]);
  }
  for (int i = 1; i <= n; ++i)
    for (int j = 0; j < obstacles(); ++j) {
      for (int k = 0; k < 3; ++k) entry(clearance_row(i, j), 4 * (i - 1) + k);
      if (moving_[static_cast<size_t>(j)]) entry(clearance_row(i, j), time_variable(i));
    }
  for (const SampleRow& r : sample_rows_) {
    const SampleElement& e = sample_elements_[static_cast<size_t>(r.segment - 1)];
    const bool all = moving_[static_cast<size_t>(r.obstacle)];
    for (int l = 0; l < e.locals; ++l)
      if (all || e.position[l]) entry(r.row, e.global[l]);
  }

  // Hessian pattern: every pair of variables that share an element.
  std::vector<char> used(static_cast<size_t>(nv * nv), 0);
  auto pairs = [&](const int* global, int locals) {
    for (int a = 0; a < locals; ++a)
      for (int b = 0; b < locals; ++b)
        if (global[a] >= global[b]) used[static_cast<size_t>(global[a] * nv + global[b])] = 1;
  };
  for (const SegmentElement& e : segments_) pairs(e.global, e.locals);
  for (const SampleElement& e : sample_elements_) pairs(e.global, e.locals);
  for (int i = 1; i <= n; ++i) {
    const int g[4] = {4 * (i - 1), 4 * (i - 1) + 1, 4 * (i - 1) + 2, time_variable(i)};
    pairs(g, 4);
  }
  hess_index_.assign(static_cast<size_t>(nv * nv), -1);
  for (int r = 0; r < nv; ++r)
    for (int c = 0; c <= r; ++c)
      if (used[static_cast<size_t>(r * nv + c)]) {
        hess_index_[static_cast<size_t>(r * nv + c)] = static_cast<int>(hess_rows_.size());
        hess_rows_.push_back(r);
        hess_cols_.push_back(c);
      }
}

void GeometricNlp::variable_bounds(double* lower, double* upper) const {
  const StateBounds& b = spec_.state_bounds;
  const Interval box[4] = {b.x, b.y, b.z, b.v};
  for (int i = 0; i < n_points_; ++i)
    for (int k = 0; k < 4; ++k) {
      lower[4 * i + k] = box[k].lo;
      upper[4 * i + k] = box[k].hi;
    }
  for (int i = 1; i <= n_points_; ++i) {  // times: tied by their equalities only
    lower[time_variable(i)] = -kIpoptInf;
    upper[time_variable(i)] = kIpoptInf;
  }
}

const GeometricNlp::SegmentJet& GeometricNlp::segment_constraint(const SegmentElement& e,
                                                                 int kind) const {
  switch (kind) {
    case 0: return e.out.gamma;
    case 1: return e.out.accel_shifted;
    case 2: return e.out.pitch_low;
    case 3: return e.out.pitch_high;
    case 4: return e.out.yaw_scaled;
    case 5: return e.out.mid_accel_low;
    case 6: return e.out.mid_accel_high;
    case 7: return e.out.mid_pitch_low;
    case 8: return e.out.mid_pitch_high;
    default: return e.out.mid_yaw_scaled;
  }
}

bool GeometricNlp::set_point(const double* w) {
  const int n = n_points_, nv = variables();
  w_.assign(w, w + nv);
  for (int i = 1; i <= n + 1; ++i) {
    SegmentElement& e = segments_[static_cast<size_t>(i - 1)];
    evaluate_segment_element(i, w, e);
    for (int k = 0; k < segment_kinds(); ++k)
      if (!jet_finite(segment_constraint(e, k))) return false;
    if (!jet_finite(e.out.length_squared) || !jet_finite(e.out.duration) || !jet_finite(e.out.spacing))
      return false;
  }
  for (int i = 1; i <= n; ++i) {
    const double* p = &w[4 * (i - 1)];
    const ObstacleJet x = ObstacleJet::variable(p[0], 0), y = ObstacleJet::variable(p[1], 1),
                      z = ObstacleJet::variable(p[2], 2), t = ObstacleJet::variable(w[time_variable(i)], 3);
    for (int j = 0; j < obstacles(); ++j) {
      auto& term = obstacle_terms_[static_cast<size_t>((i - 1) * obstacles() + j)];
      term = evaluate_obstacle(x, y, z, t, obstacles_[static_cast<size_t>(j)]);
      if (!jet_finite(term.clearance) || !jet_finite(term.robustness)) return false;
    }
  }
  for (int i = 1; i <= n + 1; ++i) {
    SampleElement& e = sample_elements_[static_cast<size_t>(i - 1)];
    evaluate_samples(i, w, e);
    for (const SampleJet& h : e.h)
      if (!jet_finite(h)) return false;
  }
  return true;
}

double GeometricNlp::objective() const {
  const Weights& wt = spec_.weights;
  double f = 0;
  for (const SegmentElement& e : segments_) f += wt.kappa * e.out.length_squared.v;
  for (int i = 1; i <= n_points_; ++i) {
    const double dy = w_[static_cast<size_t>(4 * (i - 1) + 1)] - scenario_.y_ref;
    const double dz = w_[static_cast<size_t>(4 * (i - 1) + 2)] - scenario_.z_ref;
    f += wt.beta * dy * dy + wt.eta * dz * dz;
    for (int j = 0; j < obstacles(); ++j)
      f += wt.robustness * obstacle_terms_[static_cast<size_t>((i - 1) * obstacles() + j)].robustness.v;
  }
  return f;
}

void GeometricNlp::objective_gradient(double* gradient) const {
  const Weights& wt = spec_.weights;
  const int nv = variables();
  for (int k = 0; k < nv; ++k) gradient[k] = 0.0;
  for (const SegmentElement& e : segments_)
    for (int l = 0; l < e.locals; ++l) gradient[e.global[l]] += wt.kappa * e.out.length_squared.g[l];
  for (int i = 1; i <= n_points_; ++i) {
    const int base = 4 * (i - 1);
    gradient[base + 1] += 2 * wt.beta * (w_[static_cast<size_t>(base + 1)] - scenario_.y_ref);
    gradient[base + 2] += 2 * wt.eta * (w_[static_cast<size_t>(base + 2)] - scenario_.z_ref);
    for (int j = 0; j < obstacles(); ++j) {
      const ObstacleJet& r = obstacle_terms_[static_cast<size_t>((i - 1) * obstacles() + j)].robustness;
      for (int k = 0; k < 3; ++k) gradient[base + k] += wt.robustness * r.g[k];
      gradient[time_variable(i)] += wt.robustness * r.g[3];
    }
  }
}

void GeometricNlp::constraint_values(double* g) const {
  const int n = n_points_;
  for (int i = 1; i <= n + 1; ++i) {
    const SegmentElement& e = segments_[static_cast<size_t>(i - 1)];
    for (int k = 0; k < segment_kinds(); ++k) g[segment_row(i, k)] = segment_constraint(e, k).v;
  }
  for (int i = 1; i <= n; ++i) g[spacing_row(i)] = segments_[static_cast<size_t>(i)].out.spacing.v;
  for (int i = 1; i <= n; ++i) {
    const double before = i >= 2 ? w_[static_cast<size_t>(time_variable(i - 1))] : 0.0;
    g[time_row(i)] = w_[static_cast<size_t>(time_variable(i))] - before -
                     segments_[static_cast<size_t>(i - 1)].out.duration.v;
  }
  for (int i = 1; i <= n; ++i)
    for (int j = 0; j < obstacles(); ++j)
      g[clearance_row(i, j)] = obstacle_terms_[static_cast<size_t>((i - 1) * obstacles() + j)].clearance.v;
  for (int i = 1; i <= n + 1; ++i) {
    const SampleElement& e = sample_elements_[static_cast<size_t>(i - 1)];
    const int begin = sample_begin_[static_cast<size_t>(i - 1)];
    for (size_t r = 0; r < e.h.size(); ++r) g[sample_rows_[begin + r].row] = e.h[r].v;
  }
}

// Same order as build_structure.
void GeometricNlp::jacobian_values(double* values) const {
  const int n = n_points_;
  size_t at = 0;
  for (int i = 1; i <= n + 1; ++i) {
    const SegmentElement& e = segments_[static_cast<size_t>(i - 1)];
    for (int k = 0; k < segment_kinds(); ++k) {
      const SegmentJet& c = segment_constraint(e, k);
      for (int l = 0; l < e.locals; ++l) values[at++] = c.g[l];
    }
  }
  for (int i = 1; i <= n; ++i) {
    const SegmentElement& e = segments_[static_cast<size_t>(i)];
    for (int l = 0; l < e.locals; ++l) values[at++] = e.out.spacing.g[l];
  }
  for (int i = 1; i <= n; ++i) {
    values[at++] = 1.0;
    if (i >= 2) values[at++] = -1.0;
    const SegmentElement& e = segments_[static_cast<size_t>(i - 1)];
    for (int l = 0; l < e.locals; ++l) values[at++] = -e.out.duration.g[l];
  }
  for (int i = 1; i <= n; ++i)
    for (int j = 0; j < obstacles(); ++j) {
      const ObstacleJet& h = obstacle_terms_[static_cast<size_t>((i - 1) * obstacles() + j)].clearance;
      for (int k = 0; k < 3; ++k) values[at++] = h.g[k];
      if (moving_[static_cast<size_t>(j)]) values[at++] = h.g[3];
    }
  for (int i = 1; i <= n + 1; ++i) {
    const SampleElement& e = sample_elements_[static_cast<size_t>(i - 1)];
    const int begin = sample_begin_[static_cast<size_t>(i - 1)];
    for (size_t r = 0; r < e.h.size(); ++r) {
      const bool all = moving_[static_cast<size_t>(sample_rows_[begin + r].obstacle)];
      for (int l = 0; l < e.locals; ++l)
        if (all || e.position[l]) values[at++] = e.h[r].g[l];
    }
  }
}

template <int K>
void GeometricNlp::add_hessian(const Jet<K>& f, const int* global, int locals, double factor,
                               double* values) const {
  if (factor == 0.0) return;
  for (int a = 0; a < locals; ++a)
    for (int b = 0; b < locals; ++b)
      if (global[a] >= global[b]) values[hessian_index(global[a], global[b])] += factor * f.h[a][b];
}

void GeometricNlp::hessian_values(double objective_factor, const double* multipliers, double* values) const {
  const int n = n_points_;
  const Weights& wt = spec_.weights;
  std::fill(values, values + hessian_nonzeros(), 0.0);
  for (int i = 1; i <= n + 1; ++i) {
    const SegmentElement& e = segments_[static_cast<size_t>(i - 1)];
    add_hessian(e.out.length_squared, e.global, e.locals, objective_factor * wt.kappa, values);
    for (int k = 0; k < segment_kinds(); ++k)
      add_hessian(segment_constraint(e, k), e.global, e.locals, multipliers[segment_row(i, k)], values);
    if (i >= 2) add_hessian(e.out.spacing, e.global, e.locals, multipliers[spacing_row(i - 1)], values);
    if (i <= n) add_hessian(e.out.duration, e.global, e.locals, -multipliers[time_row(i)], values);
  }
  for (int i = 1; i <= n; ++i) {
    const int base = 4 * (i - 1);
    values[hessian_index(base + 1, base + 1)] += objective_factor * 2 * wt.beta;
    values[hessian_index(base + 2, base + 2)] += objective_factor * 2 * wt.eta;
    const int g[4] = {base, base + 1, base + 2, time_variable(i)};
    for (int j = 0; j < obstacles(); ++j) {
      const auto& term = obstacle_terms_[static_cast<size_t>((i - 1) * obstacles() + j)];
      add_hessian(term.robustness, g, 4, objective_factor * wt.robustness, values);
      add_hessian(term.clearance, g, 4, multipliers[clearance_row(i, j)], values);
    }
  }
  for (int i = 1; i <= n + 1; ++i) {
    const SampleElement& e = sample_elements_[static_cast<size_t>(i - 1)];
    const int begin = sample_begin_[static_cast<size_t>(i - 1)];
    for (size_t r = 0; r < e.h.size(); ++r)
      add_hessian(e.h[r], e.global, e.locals, multipliers[sample_rows_[begin + r].row], values);
  }
}

}  // namespace trajgen::ipopt
