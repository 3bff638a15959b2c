// The geometric problem of problem.md Sec. 3 as a smooth NLP with exact first
// and second derivatives, independent of any NLP solver (the Ipopt adapter
// and the derivative tests both use it).
//
// Unknowns w = (x_i, y_i, z_i, v_i), i = 1..N, at w[4(i-1) + k]; v_{N+1} := v_N.
// Constraint rows, in this order:
//   5 per segment i = 1..N+1: gamma_i, a_i - a_lo, omega_gamma_i + g cos/v (low),
//                             omega_gamma_i - omega_gamma_hi, omega_psi_i cos gamma_i
//   N spacing equalities     delta s_{i+1}^2 - delta s_i^2 = 0, i = 1..N
//   n*N clearances           h_j(P_i, t_i) >= eps_s, row of (i, j) = i-1 then j
// The moving-obstacle time t_i = sum_{k<=i} delta t_k is a function of every
// point and speed up to i: its gradient and Hessian enter by the chain rule,
// so clearance rows of moving obstacles are dense up to point i and the
// Hessian of the Lagrangian is dense (given as its full lower triangle).
#pragma once
#include <vector>

#include "ipopt/geometric_elements.hpp"
#include "spec/scenario.hpp"
#include "spec/spec.hpp"

namespace trajgen::ipopt {

class GeometricNlp {
 public:
  GeometricNlp(const Spec& spec, const Scenario& scenario);

  int points() const { return n_points_; }
  int variables() const { return 4 * n_points_; }
  int constraints() const { return static_cast<int>(row_lower_.size()); }
  int obstacles() const { return static_cast<int>(obstacles_.size()); }

  // Rows of each kind (see the header comment).
  int segment_row(int segment, int kind) const { return 5 * (segment - 1) + kind; }
  int spacing_row(int i) const { return 5 * (n_points_ + 1) + (i - 1); }
  int clearance_row(int i, int j) const {
    return 5 * (n_points_ + 1) + n_points_ + (i - 1) * obstacles() + j;
  }

  void variable_bounds(double* lower, double* upper) const;
  const std::vector<double>& constraint_lower() const { return row_lower_; }
  const std::vector<double>& constraint_upper() const { return row_upper_; }
  // The paper's start: points equally spaced on the line from start to goal, v = v_min.
  std::vector<double> starting_point() const;

  // Evaluates every local element at w; later calls read from that.
  // false if any value or derivative is not finite (then nothing else is valid).
  bool set_point(const double* w);

  double objective() const;
  void objective_gradient(double* gradient) const;
  void constraint_values(double* g) const;
  // Jacobian in triplet form; structure fixed, values in the same order.
  const std::vector<int>& jacobian_rows() const { return jac_rows_; }
  const std::vector<int>& jacobian_cols() const { return jac_cols_; }
  void jacobian_values(double* values) const;
  // Lower triangle (row >= col), row by row: entry (r, c) at r (r + 1) / 2 + c.
  int hessian_nonzeros() const { return variables() * (variables() + 1) / 2; }
  void hessian_values(double objective_factor, const double* multipliers, double* values) const;

  // The times t_1..t_N of the current point (t[0] = t_0 = 0).
  const std::vector<double>& times() const { return times_; }

 private:
  static constexpr int kSegmentLocals = 12;
  using SegmentJet = Jet<kSegmentLocals>;
  using ObstacleJet = Jet<4>;

  struct SegmentElement {
    int locals = 0;
    int global[kSegmentLocals];  // global index of each local variable
    SegmentOutput<SegmentJet> out;
  };

  void build_structure();
  void evaluate_segment_element(int segment, const double* w, SegmentElement& e) const;
  const SegmentJet& segment_constraint(const SegmentElement& e, int kind) const;

  int n_points_;
  Spec spec_;
  Scenario scenario_;
  SegmentConstants constants_{};
  std::vector<ObstacleConstants> obstacles_;
  std::vector<bool> moving_;
  std::vector<double> row_lower_, row_upper_;
  std::vector<int> jac_rows_, jac_cols_;

  // State of the last set_point.
  std::vector<double> w_;
  std::vector<SegmentElement> segments_;  // [i - 1], i = 1..N+1
  std::vector<double> times_;             // t_0..t_N
  std::vector<double> time_gradient_;     // [(i - 1) * 4N + k] = d t_i / d w_k, i = 1..N
  std::vector<ObstacleOutput<ObstacleJet>> obstacle_terms_;  // [(i - 1) * n + j]
};

}  // namespace trajgen::ipopt
