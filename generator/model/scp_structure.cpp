// Builds the fixed pattern of the SCP subproblem and the layout tables.
#include "model/scp_structure.hpp"

#include <algorithm>
#include <map>
#include <utility>
#include "spec/spec.hpp"

namespace trajgen {
namespace {

// Collects (row, col) entries in any order, then freezes them into a CSC
// pattern with sorted unique row indices and answers "where is (row, col)".
class PatternBuilder {
 public:
  PatternBuilder(int rows, int cols) : rows_(rows), cols_(cols) {}
  void add(int row, int col) { entries_.emplace(std::make_pair(col, row), 0); }
  CscPattern freeze() {
    CscPattern p;
    p.rows = rows_;
    p.cols = cols_;
    p.colptr.assign(static_cast<size_t>(cols_) + 1, 0);
    int k = 0;
    for (auto& [key, pos] : entries_) {  // std::map iterates column-major, rows sorted
      pos = k++;
      p.rowind.push_back(key.second);
      ++p.colptr[static_cast<size_t>(key.first) + 1];
    }
    for (int c = 0; c < cols_; ++c) p.colptr[c + 1] += p.colptr[c];
    return p;
  }
  int position(int row, int col) const { return entries_.at(std::make_pair(col, row)); }

 private:
  int rows_, cols_;
  std::map<std::pair<int, int>, int> entries_;
};

}  // namespace

ScpStructure build_scp_structure(const Spec& spec) {
  ScpStructure s;
  const int N = spec.points, cap = spec.obstacle_slots;
  s.points = N;
  s.capacity = spec.obstacle_capacity;
  s.slots = cap;
  const int seg_slots = spec.segment_slots;
  s.segment_slots = seg_slots;
  const int nw = 4 * N;
  s.slack_clearance = nw;
  s.slack_segment = nw + N;
  s.slack_spacing = nw + N + (N + 1);
  s.time = nw + s.n_slacks();
  const int n = s.time + N;

  s.row_clearance = 0;
  s.row_segment_clearance = s.row_clearance + N * cap;
  s.row_segment = s.row_segment_clearance + (N + 1) * seg_slots;
  s.row_spacing = s.row_segment + (N + 1) * kSegmentRows;
  s.row_slack = s.row_spacing + 2 * N;
  s.row_lower = s.row_slack + s.n_slacks();
  s.row_upper = s.row_lower + nw;
  const int m = s.row_upper + nw;

  // Global index of coordinate c (0..3 = x y z v) of point k, or -1 when the
  // point is fixed data (P_0, P_{N+1}) or outside 0..N+1. v_{N+1} := v_N.
  auto var = [&](int k, int c) -> int {
    if (c == 3 && k == N + 1) k = N;
    if (k < 1 || k > N) return -1;
    return 4 * (k - 1) + c;
  };

  auto tvar = [&](int k) { return k >= 1 && k <= N ? s.time + (k - 1) : -1; };
  // Local variable lists of each row kind, as global indices (-1: fixed).
  std::vector<int> seg_vars(static_cast<size_t>(N + 1) * kSegmentLocals);
  for (int i = 1; i <= N + 1; ++i) {
    int* v = &seg_vars[static_cast<size_t>(i - 1) * kSegmentLocals];
    for (int c = 0; c < 3; ++c) {
      v[c] = var(i - 2, c);
      v[3 + c] = var(i - 1, c);
      v[6 + c] = var(i, c);
    }
    v[9] = var(i - 1, 3);
    v[10] = var(i, 3);
    v[11] = s.slack_segment + (i - 1);
  }
  std::vector<int> segc_vars(static_cast<size_t>(N + 1) * kSegmentClearanceLocals);
  for (int i = 1; i <= N + 1; ++i) {
    int* v = &segc_vars[static_cast<size_t>(i - 1) * kSegmentClearanceLocals];
    for (int c = 0; c < 3; ++c) {
      v[c] = var(i - 1, c);
      v[3 + c] = var(i, c);
    }
    v[6] = tvar(i - 1);
    v[7] = tvar(i);
    v[8] = s.slack_segment + (i - 1);
  }
  std::vector<int> spc_vars(static_cast<size_t>(N) * kSpacingLocals);
  for (int i = 1; i <= N; ++i) {
    int* v = &spc_vars[static_cast<size_t>(i - 1) * kSpacingLocals];
    for (int c = 0; c < 3; ++c) {
      v[c] = var(i - 1, c);
      v[3 + c] = var(i, c);
      v[6 + c] = var(i + 1, c);
    }
    v[9] = s.slack_spacing + (i - 1);
  }

  PatternBuilder g(m, n);
  for (int i = 1; i <= N; ++i)
    for (int j = 0; j < cap; ++j) {
      const int row = s.row_clearance + (i - 1) * cap + j;
      for (int c = 0; c < 3; ++c) g.add(row, var(i, c));
      g.add(row, s.slack_clearance + (i - 1));
      g.add(row, tvar(i));
    }
  for (int i = 1; i <= N + 1; ++i)
    for (int k = 0; k < seg_slots; ++k)
      for (int l = 0; l < kSegmentClearanceLocals; ++l) {
        const int col = segc_vars[static_cast<size_t>(i - 1) * kSegmentClearanceLocals + l];
        if (col >= 0) g.add(s.row_segment_clearance + (i - 1) * seg_slots + k, col);
      }
  for (int i = 1; i <= N + 1; ++i)
    for (int r = 0; r < kSegmentRows; ++r)
      for (int l = 0; l < kSegmentLocals; ++l) {
        const int col = seg_vars[static_cast<size_t>(i - 1) * kSegmentLocals + l];
        if (col >= 0) g.add(s.row_segment + (i - 1) * kSegmentRows + r, col);
      }
  for (int i = 1; i <= N; ++i)
    for (int r = 0; r < 2; ++r)
      for (int l = 0; l < kSpacingLocals; ++l) {
        const int col = spc_vars[static_cast<size_t>(i - 1) * kSpacingLocals + l];
        if (col >= 0) g.add(s.row_spacing + 2 * (i - 1) + r, col);
      }
  for (int k = 0; k < s.n_slacks(); ++k) g.add(s.row_slack + k, nw + k);
  for (int k = 0; k < nw; ++k) {
    g.add(s.row_lower + k, k);
    g.add(s.row_upper + k, k);
  }

  // P: diagonal of everything (slacks too, so regularisation has a slot),
  // the spacing chain between neighbouring points, the robustness block.
  PatternBuilder p(n, n);
  for (int k = 0; k < n; ++k) p.add(k, k);
  for (int i = 1; i < N; ++i)
    for (int c = 0; c < 3; ++c) p.add(var(i, c), var(i + 1, c));
  for (int i = 1; i <= N; ++i)
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b) p.add(var(i, a), var(i, b));

  // Time equations, row i-1: locals P_{i-1}, P_i, v_{i-1}, v_i, t_{i-1}, t_i.
  std::vector<int> time_vars(static_cast<size_t>(N) * kTimeLocals);
  PatternBuilder a(N, n);
  for (int i = 1; i <= N; ++i) {
    int* v = &time_vars[static_cast<size_t>(i - 1) * kTimeLocals];
    for (int c = 0; c < 3; ++c) {
      v[c] = var(i - 1, c);
      v[3 + c] = var(i, c);
    }
    v[6] = var(i - 1, 3);
    v[7] = var(i, 3);
    v[8] = tvar(i - 1);
    v[9] = tvar(i);
    for (int l = 0; l < kTimeLocals; ++l)
      if (v[l] >= 0) a.add(i - 1, v[l]);
  }

  s.pattern.n = n;
  s.pattern.p = N;
  s.pattern.m = m;
  s.pattern.G = g.freeze();
  s.pattern.P = p.freeze();
  s.pattern.A = a.freeze();
  for (int i = 1; i <= N; ++i)
    for (int l = 0; l < kTimeLocals; ++l) {
      const int col = time_vars[static_cast<size_t>(i - 1) * kTimeLocals + l];
      s.time_pos.push_back(col < 0 ? -1 : a.position(i - 1, col));
    }

  auto gpos = [&](int row, int col) { return col < 0 ? -1 : g.position(row, col); };
  for (int i = 1; i <= N; ++i)
    for (int j = 0; j < cap; ++j) {
      const int row = s.row_clearance + (i - 1) * cap + j;
      for (int c = 0; c < 3; ++c) s.clearance_pos.push_back(gpos(row, var(i, c)));
      s.clearance_pos.push_back(gpos(row, s.slack_clearance + (i - 1)));
      s.clearance_pos.push_back(gpos(row, tvar(i)));
    }
  for (int i = 1; i <= N + 1; ++i)
    for (int k = 0; k < seg_slots; ++k)
      for (int l = 0; l < kSegmentClearanceLocals; ++l)
        s.segment_clearance_pos.push_back(
            gpos(s.row_segment_clearance + (i - 1) * seg_slots + k,
                 segc_vars[static_cast<size_t>(i - 1) * kSegmentClearanceLocals + l]));
  for (int i = 1; i <= N + 1; ++i)
    for (int r = 0; r < kSegmentRows; ++r)
      for (int l = 0; l < kSegmentLocals; ++l)
        s.segment_pos.push_back(gpos(s.row_segment + (i - 1) * kSegmentRows + r,
                                     seg_vars[static_cast<size_t>(i - 1) * kSegmentLocals + l]));
  for (int i = 1; i <= N; ++i)
    for (int r = 0; r < 2; ++r)
      for (int l = 0; l < kSpacingLocals; ++l)
        s.spacing_pos.push_back(gpos(s.row_spacing + 2 * (i - 1) + r,
                                     spc_vars[static_cast<size_t>(i - 1) * kSpacingLocals + l]));
  for (int k = 0; k < s.n_slacks(); ++k) s.slack_pos.push_back(gpos(s.row_slack + k, nw + k));
  for (int k = 0; k < nw; ++k) {
    s.lower_pos.push_back(gpos(s.row_lower + k, k));
    s.upper_pos.push_back(gpos(s.row_upper + k, k));
  }
  for (int k = 0; k < n; ++k) s.p_diag_pos.push_back(p.position(k, k));
  for (int i = 1; i < N; ++i)
    for (int c = 0; c < 3; ++c) s.p_chain_pos.push_back(p.position(var(i, c), var(i + 1, c)));
  for (int i = 1; i <= N; ++i)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        s.p_block_pos.push_back(p.position(var(i, std::min(a, b)), var(i, std::max(a, b))));
  return s;
}

}  // namespace trajgen
