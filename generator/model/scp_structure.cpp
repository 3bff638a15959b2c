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

  auto var = [&](int k, int c) { return s.variable(k, c); };
  auto tvar = [&](int k) { return s.time_variable(k); };

  // Each family of G rows described once: instance i (1-based) has `rows`
  // consecutive rows from first + (i - 1) rows, every one over the same local
  // variables (global indices, -1: fixed data); the pattern gets their
  // entries, the family's position table their places, [instance][row][local].
  struct RowFamily {
    int first, instances, rows;
    std::vector<int> locals;  // [instance][locals per row]
    std::vector<int>* positions;
    int width() const { return static_cast<int>(locals.size()) / instances; }
    int* at(int i) { return &locals[static_cast<size_t>(i - 1) * width()]; }
    const int* of(int i) const { return &locals[static_cast<size_t>(i - 1) * width()]; }
  };
  auto family = [](int first, int instances, int rows, int width, std::vector<int>* positions) {
    return RowFamily{first, instances, rows, std::vector<int>(static_cast<size_t>(instances) * width), positions};
  };
  RowFamily clearance = family(s.row_clearance, N, cap, kClearanceLocals, &s.clearance_pos);
  for (int i = 1; i <= N; ++i) {
    int* v = clearance.at(i);
    namespace L = clearance_local;
    for (int c = 0; c < 3; ++c) v[L::kPoint + c] = var(i, c);
    v[L::kSlack] = s.slack_clearance + (i - 1);
    v[L::kTime] = tvar(i);
  }
  RowFamily segment_clearance =
      family(s.row_segment_clearance, N + 1, seg_slots, kSegmentClearanceLocals, &s.segment_clearance_pos);
  for (int i = 1; i <= N + 1; ++i) {
    int* v = segment_clearance.at(i);
    namespace L = segment_clearance_local;
    for (int c = 0; c < 3; ++c) {
      v[L::kFrom + c] = var(i - 1, c);
      v[L::kTo + c] = var(i, c);
    }
    v[L::kTimeFrom] = tvar(i - 1);
    v[L::kTimeTo] = tvar(i);
    v[L::kSlack] = s.slack_segment + (i - 1);
  }
  RowFamily segment = family(s.row_segment, N + 1, kSegmentRows, kSegmentLocals, &s.segment_pos);
  for (int i = 1; i <= N + 1; ++i) {
    int* v = segment.at(i);
    namespace L = segment_local;
    for (int c = 0; c < 3; ++c) {
      v[L::kPrev2 + c] = var(i - 2, c);
      v[L::kPrev + c] = var(i - 1, c);
      v[L::kCur + c] = var(i, c);
    }
    v[L::kSpeedPrev] = var(i - 1, 3);
    v[L::kSpeedCur] = var(i, 3);
    v[L::kSlack] = s.slack_segment + (i - 1);
  }
  RowFamily spacing = family(s.row_spacing, N, 2, kSpacingLocals, &s.spacing_pos);
  for (int i = 1; i <= N; ++i) {
    int* v = spacing.at(i);
    namespace L = spacing_local;
    for (int c = 0; c < 3; ++c) {
      v[L::kPrev + c] = var(i - 1, c);
      v[L::kCur + c] = var(i, c);
      v[L::kNext + c] = var(i + 1, c);
    }
    v[L::kSlack] = s.slack_spacing + (i - 1);
  }
  // One local each: the slacks' "-s <= 0" and the bounds of x y z v.
  RowFamily slack = family(s.row_slack, s.n_slacks(), 1, 1, &s.slack_pos);
  for (int k = 0; k < s.n_slacks(); ++k) slack.locals[static_cast<size_t>(k)] = nw + k;
  RowFamily lower = family(s.row_lower, nw, 1, 1, &s.lower_pos);
  RowFamily upper = family(s.row_upper, nw, 1, 1, &s.upper_pos);
  for (int k = 0; k < nw; ++k) lower.locals[static_cast<size_t>(k)] = upper.locals[static_cast<size_t>(k)] = k;
  const RowFamily* families[] = {&clearance, &segment_clearance, &segment, &spacing, &slack, &lower, &upper};

  PatternBuilder g(m, n);
  for (const RowFamily* f : families)
    for (int i = 1; i <= f->instances; ++i)
      for (int r = 0; r < f->rows; ++r)
        for (int l = 0; l < f->width(); ++l)
          if (f->of(i)[l] >= 0) g.add(f->first + (i - 1) * f->rows + r, f->of(i)[l]);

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
    namespace L = time_local;
    for (int c = 0; c < 3; ++c) {
      v[L::kPrev + c] = var(i - 1, c);
      v[L::kCur + c] = var(i, c);
    }
    v[L::kSpeedPrev] = var(i - 1, 3);
    v[L::kSpeedCur] = var(i, 3);
    v[L::kTimePrev] = tvar(i - 1);
    v[L::kTimeCur] = tvar(i);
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

  for (const RowFamily* f : families)
    for (int i = 1; i <= f->instances; ++i)
      for (int r = 0; r < f->rows; ++r)
        for (int l = 0; l < f->width(); ++l) {
          const int col = f->of(i)[l];
          f->positions->push_back(col < 0 ? -1 : g.position(f->first + (i - 1) * f->rows + r, col));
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
