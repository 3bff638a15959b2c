#include "ipopt/geometric_nlp.hpp"

#include <cmath>
#include <limits>

namespace trajgen::ipopt {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kSegmentKinds = 5;  // gamma, accel, pitch low, pitch high, yaw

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
}  // namespace

GeometricNlp::GeometricNlp(const Spec& spec, const Scenario& scenario)
    : n_points_(spec.points), spec_(spec), scenario_(scenario) {
  const Vehicle& v = spec.vehicle;
  constants_ = {v.mass, v.air_density, v.wing_area, v.gravity, v.cd0, v.cl_alpha,
                spec.control_bounds.alpha.hi, spec.control_bounds.bank.hi,
                spec.control_bounds.thrust.hi, spec.turn_margin};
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
  build_structure();
  segments_.resize(static_cast<size_t>(n_points_ + 1));
  times_.assign(static_cast<size_t>(n_points_ + 1), 0.0);
  time_gradient_.assign(static_cast<size_t>(n_points_ * variables()), 0.0);
  obstacle_terms_.resize(static_cast<size_t>(n_points_ * obstacles()));
}

void GeometricNlp::build_structure() {
  const int n = n_points_;
  const double accel_span = spec_.control_bounds.thrust.hi / spec_.vehicle.mass;
  const double eps_c = spec_.turn_margin;
  for (int i = 1; i <= n + 1; ++i) {
    const double lo[kSegmentKinds] = {spec_.state_bounds.gamma.lo, 0.0, eps_c, -kInf, -eps_c};
    const double hi[kSegmentKinds] = {spec_.state_bounds.gamma.hi, accel_span, kInf, 0.0, eps_c};
    for (int k = 0; k < kSegmentKinds; ++k) {
      row_lower_.push_back(lo[k]);
      row_upper_.push_back(hi[k]);
    }
  }
  for (int i = 1; i <= n; ++i) {
    row_lower_.push_back(0.0);
    row_upper_.push_back(0.0);
  }
  for (int i = 1; i <= n; ++i)
    for (int j = 0; j < obstacles(); ++j) {
      // the same level trajgen's check applies (standoff 0: eps_s, the paper)
      row_lower_.push_back(clearance_level(scenario_.obstacles[static_cast<size_t>(j)], spec_.clearance,
                                           spec_.standoff));
      row_upper_.push_back(kInf);
    }

  // Jacobian pattern: segment rows see the element's variables (points
  // i-2, i-1, i as far as they are unknowns); the spacing row i lives in
  // segment element i+1; clearance rows see P_i, and for a moving obstacle
  // every variable of points 1..i through t_i.
  auto segment_globals = [&](int segment) {
    std::vector<int> g;
    for (int p = segment - 2; p <= segment; ++p) {
      if (p < 1 || p > n) continue;
      const int comps = (p == segment - 2) ? 3 : 4;
      for (int k = 0; k < comps; ++k) g.push_back(4 * (p - 1) + k);
    }
    // Segment N+1: the goal is fixed and v_{N+1} := v_N is already listed.
    return g;
  };
  for (int i = 1; i <= n + 1; ++i) {
    const std::vector<int> g = segment_globals(i);
    for (int k = 0; k < kSegmentKinds; ++k)
      for (int col : g) {
        jac_rows_.push_back(segment_row(i, k));
        jac_cols_.push_back(col);
      }
  }
  for (int i = 1; i <= n; ++i)
    for (int col : segment_globals(i + 1)) {
      jac_rows_.push_back(spacing_row(i));
      jac_cols_.push_back(col);
    }
  for (int i = 1; i <= n; ++i)
    for (int j = 0; j < obstacles(); ++j) {
      const int end = moving_[static_cast<size_t>(j)] ? 4 * i : 4 * (i - 1) + 3;
      for (int col = moving_[static_cast<size_t>(j)] ? 0 : 4 * (i - 1); col < end; ++col) {
        jac_rows_.push_back(clearance_row(i, j));
        jac_cols_.push_back(col);
      }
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
}

std::vector<double> GeometricNlp::starting_point() const {
  std::vector<double> w(static_cast<size_t>(variables()));
  const double start[3] = {scenario_.x0, scenario_.y0, scenario_.z0};
  const double goal[3] = {scenario_.xg, scenario_.yg, scenario_.zg};
  for (int i = 1; i <= n_points_; ++i) {
    const double s = static_cast<double>(i) / (n_points_ + 1);
    for (int k = 0; k < 3; ++k) w[static_cast<size_t>(4 * (i - 1) + k)] = start[k] + s * (goal[k] - start[k]);
    w[static_cast<size_t>(4 * (i - 1) + 3)] = spec_.state_bounds.v.lo;
  }
  return w;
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
  // Same order as build_structure's segment_globals: before, from, to.
  if (in.has_before)
    for (int k = 0; k < 3; ++k) in.before[k] = coordinate(segment - 2, k);
  for (int k = 0; k < 3; ++k) in.from[k] = coordinate(segment - 1, k);
  in.v_from = coordinate(segment - 1, 3);
  for (int k = 0; k < 3; ++k) in.to[k] = coordinate(segment, k);
  in.v_to = coordinate(segment, 3);
  e.out = evaluate_segment(in, constants_);
}

const GeometricNlp::SegmentJet& GeometricNlp::segment_constraint(const SegmentElement& e,
                                                                 int kind) const {
  switch (kind) {
    case 0: return e.out.gamma;
    case 1: return e.out.accel_shifted;
    case 2: return e.out.pitch_low;
    case 3: return e.out.pitch_high;
    default: return e.out.yaw_scaled;
  }
}

bool GeometricNlp::set_point(const double* w) {
  const int n = n_points_, nv = variables();
  w_.assign(w, w + nv);
  for (int i = 1; i <= n + 1; ++i) {
    SegmentElement& e = segments_[static_cast<size_t>(i - 1)];
    evaluate_segment_element(i, w, e);
    for (int k = 0; k < kSegmentKinds; ++k)
      if (!jet_finite(segment_constraint(e, k))) return false;
    if (!jet_finite(e.out.length_squared) || !jet_finite(e.out.duration) ||
        !jet_finite(e.out.spacing))
      return false;
  }
  // t_i and its gradient by prefix sums of delta t_k.
  for (int i = 1; i <= n; ++i) {
    const SegmentElement& e = segments_[static_cast<size_t>(i - 1)];
    times_[static_cast<size_t>(i)] = times_[static_cast<size_t>(i - 1)] + e.out.duration.v;
    double* grad = &time_gradient_[static_cast<size_t>((i - 1) * nv)];
    if (i == 1)
      for (int k = 0; k < nv; ++k) grad[k] = 0.0;
    else
      for (int k = 0; k < nv; ++k) grad[k] = grad[k - nv];
    for (int l = 0; l < e.locals; ++l) grad[e.global[l]] += e.out.duration.g[l];
  }
  for (int i = 1; i <= n; ++i) {
    const double* p = &w[4 * (i - 1)];
    const ObstacleJet x = ObstacleJet::variable(p[0], 0), y = ObstacleJet::variable(p[1], 1),
                      z = ObstacleJet::variable(p[2], 2),
                      t = ObstacleJet::variable(times_[static_cast<size_t>(i)], 3);
    for (int j = 0; j < obstacles(); ++j) {
      auto& term = obstacle_terms_[static_cast<size_t>((i - 1) * obstacles() + j)];
      term = evaluate_obstacle(x, y, z, t, obstacles_[static_cast<size_t>(j)]);
      if (!jet_finite(term.clearance) || !jet_finite(term.robustness)) return false;
    }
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
    const double* grad_t = &time_gradient_[static_cast<size_t>((i - 1) * nv)];
    for (int j = 0; j < obstacles(); ++j) {
      const ObstacleJet& r = obstacle_terms_[static_cast<size_t>((i - 1) * obstacles() + j)].robustness;
      for (int k = 0; k < 3; ++k) gradient[base + k] += wt.robustness * r.g[k];
      if (r.g[3] != 0.0)
        for (int k = 0; k < 4 * i; ++k) gradient[k] += wt.robustness * r.g[3] * grad_t[k];
    }
  }
}

void GeometricNlp::constraint_values(double* g) const {
  const int n = n_points_;
  for (int i = 1; i <= n + 1; ++i) {
    const SegmentElement& e = segments_[static_cast<size_t>(i - 1)];
    for (int k = 0; k < kSegmentKinds; ++k) g[segment_row(i, k)] = segment_constraint(e, k).v;
  }
  for (int i = 1; i <= n; ++i) g[spacing_row(i)] = segments_[static_cast<size_t>(i)].out.spacing.v;
  for (int i = 1; i <= n; ++i)
    for (int j = 0; j < obstacles(); ++j)
      g[clearance_row(i, j)] = obstacle_terms_[static_cast<size_t>((i - 1) * obstacles() + j)].clearance.v;
}

// Same order as build_structure.
void GeometricNlp::jacobian_values(double* values) const {
  const int n = n_points_, nv = variables();
  size_t at = 0;
  for (int i = 1; i <= n + 1; ++i) {
    const SegmentElement& e = segments_[static_cast<size_t>(i - 1)];
    for (int k = 0; k < kSegmentKinds; ++k) {
      const SegmentJet& c = segment_constraint(e, k);
      for (int l = 0; l < e.locals; ++l) values[at++] = c.g[l];
    }
  }
  for (int i = 1; i <= n; ++i) {
    const SegmentElement& e = segments_[static_cast<size_t>(i)];
    for (int l = 0; l < e.locals; ++l) values[at++] = e.out.spacing.g[l];
  }
  for (int i = 1; i <= n; ++i) {
    const double* grad_t = &time_gradient_[static_cast<size_t>((i - 1) * nv)];
    for (int j = 0; j < obstacles(); ++j) {
      const ObstacleJet& h = obstacle_terms_[static_cast<size_t>((i - 1) * obstacles() + j)].clearance;
      if (moving_[static_cast<size_t>(j)]) {
        for (int col = 0; col < 4 * i; ++col) {
          const int k = col - 4 * (i - 1);
          values[at++] = h.g[3] * grad_t[col] + (k >= 0 && k < 3 ? h.g[k] : 0.0);
        }
      } else {
        for (int k = 0; k < 3; ++k) values[at++] = h.g[k];
      }
    }
  }
}

void GeometricNlp::hessian_values(double objective_factor, const double* multipliers,
                                  double* values) const {
  const int n = n_points_, nv = variables();
  const Weights& wt = spec_.weights;
  std::vector<double> H(static_cast<size_t>(nv * nv), 0.0);
  auto at = [&](int r, int c) -> double& { return H[static_cast<size_t>(r * nv + c)]; };
  auto add_segment = [&](const SegmentElement& e, const SegmentJet& f, double factor) {
    if (factor == 0.0) return;
    for (int a = 0; a < e.locals; ++a)
      for (int b = 0; b < e.locals; ++b) at(e.global[a], e.global[b]) += factor * f.h[a][b];
  };
  for (int i = 1; i <= n + 1; ++i) {
    const SegmentElement& e = segments_[static_cast<size_t>(i - 1)];
    add_segment(e, e.out.length_squared, objective_factor * wt.kappa);
    for (int k = 0; k < kSegmentKinds; ++k)
      add_segment(e, segment_constraint(e, k), multipliers[segment_row(i, k)]);
    if (i >= 2) add_segment(e, e.out.spacing, multipliers[spacing_row(i - 1)]);
  }
  // Obstacle terms of point i: the Lagrangian's part L_i(P_i, t_i) with
  // t_i = t_i(w). Hessian = L_PP + L_Pt (e dt' + dt e') + L_tt dt dt' + L_t d2t_i;
  // the last term is summed as sum_k (sum_{i>=k} L_t,i) d2(delta t_k).
  std::vector<double> time_weight(static_cast<size_t>(n + 2), 0.0);  // L_t of point i
  for (int i = 1; i <= n; ++i) {
    const int base = 4 * (i - 1);
    at(base + 1, base + 1) += objective_factor * 2 * wt.beta;
    at(base + 2, base + 2) += objective_factor * 2 * wt.eta;
    double L_g3 = 0, L_h[4][4] = {};
    for (int j = 0; j < obstacles(); ++j) {
      const auto& term = obstacle_terms_[static_cast<size_t>((i - 1) * obstacles() + j)];
      const double fr = objective_factor * wt.robustness, fh = multipliers[clearance_row(i, j)];
      L_g3 += fr * term.robustness.g[3] + fh * term.clearance.g[3];
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) L_h[a][b] += fr * term.robustness.h[a][b] + fh * term.clearance.h[a][b];
    }
    time_weight[static_cast<size_t>(i)] = L_g3;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) at(base + a, base + b) += L_h[a][b];
    const double* grad_t = &time_gradient_[static_cast<size_t>((i - 1) * nv)];
    for (int a = 0; a < 3; ++a) {
      if (L_h[a][3] == 0.0) continue;
      for (int k = 0; k < 4 * i; ++k) {
        at(base + a, k) += L_h[a][3] * grad_t[k];
        at(k, base + a) += L_h[a][3] * grad_t[k];
      }
    }
    if (L_h[3][3] != 0.0)
      for (int r = 0; r < 4 * i; ++r)
        for (int c = 0; c < 4 * i; ++c) at(r, c) += L_h[3][3] * grad_t[r] * grad_t[c];
  }
  double suffix = 0;
  for (int k = n; k >= 1; --k) {
    suffix += time_weight[static_cast<size_t>(k)];
    const SegmentElement& e = segments_[static_cast<size_t>(k - 1)];
    add_segment(e, e.out.duration, suffix);
  }
  size_t out = 0;
  for (int r = 0; r < nv; ++r)
    for (int c = 0; c <= r; ++c) values[out++] = at(r, c);
}

}  // namespace trajgen::ipopt
