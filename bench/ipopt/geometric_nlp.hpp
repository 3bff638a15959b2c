// The geometric problem of problem.md Sec. 3 as a smooth NLP with exact first
// and second derivatives, independent of any NLP solver (the Ipopt adapter
// and the derivative tests both use it), with the constraint set trajgen's
// runtime enforces and the verifier judges.
//
// Unknowns: w[4(i-1) + k] = (x_i, y_i, z_i, v_i), i = 1..N, v_{N+1} := v_N;
// then the times t_i at w[4N + i - 1], i = 1..N, tied to the points by
// equality rows. The times are unknowns of their own so that every row and
// the Hessian stay local (a sparse KKT system for MUMPS): with t_i as a
// function of all earlier points, each moving-obstacle row is dense and the
// factorisation of the ~2000 sampled rows took seconds per iteration. The
// problem is the same: at any feasible point t_i = sum_{k<=i} delta t_k.
//
// Constraint rows, in this order:
//   10 per segment i = 1..N+1: gamma_i, a_i - a_lo, omega_gamma_i + g cos/v (low),
//                             omega_gamma_i - omega_gamma_hi, omega_psi_i cos gamma_i
//                             (Table 4 at the end state (v_i, gamma_i)), then the
//                             same control rows at the midpoint state with the
//                             thrust bounds a_lo*, a_hi* (docs/control_bounds.md):
//                             the runtime's max(end, mid) rows, as two smooth rows each
//                             (5 per segment without NlpOptions::midpoint_rows)
//   N spacing equalities     delta s_{i+1}^2 - delta s_i^2 = 0, i = 1..N
//   N time equalities        t_i - t_{i-1} - delta t_i = 0, i = 1..N (t_0 = 0)
//   n*N clearances           h_j(P_i, t_i) >= level_j, row of (i, j) = i-1 then j
//   segment samples          h_j(P(tau), t(tau)) >= level_j at the fixed arc
//                            fractions tau of NlpOptions::sample_fractions inside
//                            every segment i = 1..N+1, every obstacle j, and for
//                            moving obstacles also at the goal at t_{N+1}: a
//                            SAMPLED version of the verifier's segment_clearance
//                            (which takes the exact minimum along the segment);
//                            then NlpOptions::extra_samples, segment by segment
// level_j = clearance_level(o_j, eps_s, standoff), the verifier's level.
#pragma once
#include <vector>

#include "ipopt/geometric_elements.hpp"
#include "spec/scenario.hpp"
#include "spec/spec.hpp"

namespace trajgen::ipopt {

// Which rows beyond the paper's the NLP carries (default: the constraint set
// trajgen's runtime enforces and the verifier judges).
struct ExtraSample {
  int segment;     // 1..N+1
  double tau;      // in (0, 1)
  int obstacle;    // j
};
struct NlpOptions {
  bool midpoint_rows = true;                                 // control rows at the midpoint state
  std::vector<double> sample_fractions = {0.25, 0.5, 0.75};  // in (0, 1), every segment and obstacle
  // One more sample row each (the exchange rounds of run_ipopt add the
  // verifier's argmin of a segment that dips below the level).
  std::vector<ExtraSample> extra_samples;
  // Sample rows ask h >= level + this: between samples the exact minimum can
  // only be lower, and without a margin the exchange rounds close the last
  // dips only linearly (seed 1: -1.3e-3, -3.5e-4, ... -2e-5 after 6 solves).
  // 1e-4 in h = ln S is about 1e-4 a / p metres on an axis of semi-axis a.
  double sample_margin = 1e-4;
};

class GeometricNlp {
 public:
  GeometricNlp(const Spec& spec, const Scenario& scenario, const NlpOptions& options = {});

  int points() const { return n_points_; }
  int geometric_variables() const { return 4 * n_points_; }
  int variables() const { return 5 * n_points_; }
  int time_variable(int i) const { return 4 * n_points_ + i - 1; }  // t_i, i = 1..N
  int constraints() const { return static_cast<int>(row_lower_.size()); }
  int obstacles() const { return static_cast<int>(obstacles_.size()); }

  // Rows of each kind (see the header comment). kind 0..4 at the end
  // state, 5..9 the midpoint rows (absent when midpoint_rows is off).
  int segment_kinds() const { return options_.midpoint_rows ? 10 : 5; }
  int segment_row(int segment, int kind) const { return segment_kinds() * (segment - 1) + kind; }
  int spacing_row(int i) const { return segment_kinds() * (n_points_ + 1) + (i - 1); }
  int time_row(int i) const { return segment_kinds() * (n_points_ + 1) + n_points_ + (i - 1); }
  int clearance_row(int i, int j) const {
    return segment_kinds() * (n_points_ + 1) + 2 * n_points_ + (i - 1) * obstacles() + j;
  }
  // Sample rows: one per (segment, fraction, obstacle) as listed by samples().
  struct SampleRow {
    int segment;   // 1..N+1
    double tau;    // arc fraction (1: the goal at t_{N+1})
    int obstacle;  // j
    int row;       // constraint index
  };
  const std::vector<SampleRow>& samples() const { return sample_rows_; }

  void variable_bounds(double* lower, double* upper) const;
  const std::vector<double>& constraint_lower() const { return row_lower_; }
  const std::vector<double>& constraint_upper() const { return row_upper_; }
  // The 4N geometric unknowns completed with their times (Eq. 13).
  std::vector<double> with_times(const std::vector<double>& geometric) const;
  // The paper's start: points equally spaced on the line from start to goal,
  // v = v_min, and their times.
  std::vector<double> starting_point() const;
  // Where Ipopt starts (the paper's start unless set): 4N geometric
  // unknowns (the times are added) or all variables().
  void set_start(const std::vector<double>& w);
  const std::vector<double>& start() const { return start_; }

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
  // Hessian of the Lagrangian, lower triangle (row >= col) in triplet form.
  int hessian_nonzeros() const { return static_cast<int>(hess_rows_.size()); }
  const std::vector<int>& hessian_rows() const { return hess_rows_; }
  const std::vector<int>& hessian_cols() const { return hess_cols_; }
  void hessian_values(double objective_factor, const double* multipliers, double* values) const;

  // The times t_0..t_N of the current point, from its time unknowns (t_0 = 0).
  std::vector<double> times() const;

 private:
  static constexpr int kSegmentLocals = 12;
  using SegmentJet = Jet<kSegmentLocals>;
  using ObstacleJet = Jet<4>;  // x_i, y_i, z_i, t_i
  // x, y, z, v of P_{i-1} and P_i as far as they are unknowns, and t_{i-1}.
  static constexpr int kSampleLocals = 9;
  using SampleJet = Jet<kSampleLocals>;

  struct SegmentElement {
    int locals = 0;
    int global[kSegmentLocals];  // global index of each local variable
    SegmentOutput<SegmentJet> out;
  };
  struct SampleElement {
    int locals = 0;
    int global[kSampleLocals];
    bool position[kSampleLocals];  // a coordinate x, y or z (what stationary obstacles see)
    std::vector<SampleJet> h;      // one per sample row of the segment
  };

  void build_structure();
  void evaluate_segment_element(int segment, const double* w, SegmentElement& e) const;
  void evaluate_samples(int segment, const double* w, SampleElement& e) const;
  const SegmentJet& segment_constraint(const SegmentElement& e, int kind) const;
  std::vector<int> segment_globals(int segment) const;
  std::vector<int> sample_globals(int segment, bool positions_only) const;
  // The Hessian entry of (r, c) in the lower triangle.
  int hessian_index(int r, int c) const {
    return r >= c ? hess_index_[static_cast<size_t>(r * variables() + c)]
                  : hess_index_[static_cast<size_t>(c * variables() + r)];
  }
  template <int K>
  void add_hessian(const Jet<K>& f, const int* global, int locals, double factor, double* values) const;

  int n_points_;
  Spec spec_;
  Scenario scenario_;
  NlpOptions options_;
  SegmentConstants constants_{};
  std::vector<ObstacleConstants> obstacles_;
  std::vector<bool> moving_;
  std::vector<double> start_;
  std::vector<double> row_lower_, row_upper_;
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<int> hess_rows_, hess_cols_, hess_index_;
  std::vector<SampleRow> sample_rows_;
  std::vector<int> sample_begin_;  // [i - 1] .. [i]: segment i's entries of sample_rows_

  // State of the last set_point.
  std::vector<double> w_;
  std::vector<SegmentElement> segments_;                     // [i - 1], i = 1..N+1
  std::vector<ObstacleOutput<ObstacleJet>> obstacle_terms_;  // [(i - 1) * n + j]
  std::vector<SampleElement> sample_elements_;               // [i - 1], i = 1..N+1
};

}  // namespace trajgen::ipopt
