// The SCP subproblem's pattern and layout tables: sizes, and every table
// entry points at the CSC slot of the (row, column) it claims.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <vector>
#include "model/scp_structure.hpp"
#include "model/layout_emitter.hpp"
#include "qp/c_literals.hpp"

using namespace trajgen;

namespace {

// (row, col) of CSC position k.
std::pair<int, int> entry_of(const CscPattern& p, int k) {
  for (int c = 0; c < p.cols; ++c)
    if (k >= p.colptr[c] && k < p.colptr[c + 1]) return {p.rowind[k], c};
  return {-1, -1};
}

}  // namespace

TEST_CASE("sizes of the N = 30 subproblem", "[model]") {
  Spec spec;
  const ScpStructure s = build_scp_structure(spec);
  const int N = 30, cap = spec.obstacle_slots;  // rows per point: the slots, not the capacity
  CHECK(cap == 4);
  CHECK(s.pattern.n == 4 * N + 3 * N + 1 + N);
  CHECK(s.pattern.p == N);
  CHECK(s.pattern.A.nnz() == 10 * N - 5);  // the first equation has t_0, P_0, v_0 as data
  const int seg_slots = spec.segment_slots;
  CHECK(seg_slots == 2);
  CHECK(s.pattern.m == N * cap + (N + 1) * seg_slots + 8 * (N + 1) + 2 * N + (3 * N + 1) + 8 * N);
  CHECK(s.pattern.G.nnz() > 0);
  // rows sorted, unique in each column
  for (const CscPattern* p : {&s.pattern.P, &s.pattern.G})
    for (int c = 0; c < p->cols; ++c)
      for (int k = p->colptr[c] + 1; k < p->colptr[c + 1]; ++k) CHECK(p->rowind[k - 1] < p->rowind[k]);
  // P is upper triangular
  for (int c = 0; c < s.pattern.n; ++c)
    for (int k = s.pattern.P.colptr[c]; k < s.pattern.P.colptr[c + 1]; ++k) CHECK(s.pattern.P.rowind[k] <= c);
}

TEST_CASE("layout tables point at their (row, column)", "[model]") {
  Spec spec;
  spec.points = 5;
  spec.obstacle_capacity = 7;
  spec.obstacle_slots = 3;
  const ScpStructure s = build_scp_structure(spec);
  const int N = 5, cap = 3;
  CHECK(s.capacity == 7);
  CHECK(s.slots == 3);
  const CscPattern& G = s.pattern.G;
  for (int i = 1; i <= N; ++i)
    for (int j = 0; j < cap; ++j)
      for (int l = 0; l < kClearanceLocals; ++l) {
        const int pos = s.clearance_pos[((i - 1) * cap + j) * kClearanceLocals + l];
        const auto [row, col] = entry_of(G, pos);
        CHECK(row == s.row_clearance + (i - 1) * cap + j);
        CHECK(col == (l < 3 ? 4 * (i - 1) + l : l == 3 ? s.slack_clearance + i - 1 : s.time + i - 1));
      }
  // segment 1: P_{-1}, P_0, v_0 are data; segment N+1: v_{N+1} shares v_N's slot
  for (int l = 0; l < 6; ++l) CHECK(s.segment_pos[l] == -1);
  CHECK(s.segment_pos[9] == -1);
  const int last = (N * kSegmentRows) * kSegmentLocals;
  CHECK(s.segment_pos[last + 9] == s.segment_pos[last + 10]);
  CHECK(entry_of(G, s.segment_pos[last + 10]).second == 4 * (N - 1) + 3);
  for (int l = 6; l < 9; ++l) CHECK(s.segment_pos[last + l] == -1);  // P_{N+1}
  // segment clearance rows: P_{i-1}, P_i, t_{i-1}, t_i, the segment's slack
  const int seg_slots = spec.segment_slots;
  REQUIRE(seg_slots == 2);
  for (int i = 1; i <= N + 1; ++i)
    for (int k = 0; k < seg_slots; ++k)
      for (int l = 0; l < kSegmentClearanceLocals; ++l) {
        const int pos = s.segment_clearance_pos[((i - 1) * seg_slots + k) * kSegmentClearanceLocals + l];
        const int point = l < 3 ? i - 1 : l < 6 ? i : -1, tpoint = l == 6 ? i - 1 : l == 7 ? i : -1;
        const bool data = (point == 0 || point == N + 1) || tpoint == 0 || tpoint == N + 1;
        INFO("segment " << i << " slot " << k << " local " << l);
        if (data) {
          CHECK(pos == -1);
          continue;
        }
        const auto [row, col] = entry_of(G, pos);
        CHECK(row == s.row_segment_clearance + (i - 1) * seg_slots + k);
        const int expect = point >= 0 ? 4 * (point - 1) + l % 3
                           : tpoint >= 0 ? s.time + tpoint - 1
                                         : s.slack_segment + i - 1;
        CHECK(col == expect);
      }
  std::set<int> all;
  for (int p : s.slack_pos) all.insert(p);
  for (int p : s.lower_pos) all.insert(p);
  for (int p : s.upper_pos) all.insert(p);
  CHECK(all.size() == s.slack_pos.size() + 2 * s.lower_pos.size());
  for (int k = 0; k < s.pattern.n; ++k) CHECK(entry_of(s.pattern.P, s.p_diag_pos[k]) == std::make_pair(k, k));
  for (int i = 1; i < N; ++i)
    for (int c = 0; c < 3; ++c)
      CHECK(entry_of(s.pattern.P, s.p_chain_pos[3 * (i - 1) + c]) ==
            std::make_pair(4 * (i - 1) + c, 4 * i + c));
}

TEST_CASE("C literals read back to the same double", "[model]") {
  for (double v : {0.1, 8.0, -1.0, 1e-30, 3.7975, 0.7853981633974483, 1e300}) {
    const std::string s = c_double(v);
    CHECK(std::stod(s) == v);
    CHECK(s.find_first_of(".eE") != std::string::npos);
  }
  CHECK_THROWS(c_double(1.0 / 0.0));
  CHECK_THROWS(c_double(std::nan("")));
}

TEST_CASE("C initialisers: the two layouts of the emitters", "[model]") {
  CHECK(c_int_array({}) == "{ 0 }");  // C has no zero-length arrays
  CHECK(c_int_array({1, -2, 3}) == "{ 1, -2, 3 }");
  CHECK(c_int_array(std::vector<int>(40, 1000)).find("\n ") != std::string::npos);  // wrapped
  CHECK(c_int_array({1, 2, 3}, 2, true) == "{\n  1, 2,\n  3,\n}");
  CHECK(c_initializer({"0.5", "1.0", "2.0"}, 2) == "{\n  0.5, 1.0,\n  2.0\n}");
}
