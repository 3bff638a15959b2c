// The SCP subproblem of the geometric problem (docs/scp_subproblem.md) as a
// fixed QP structure: the pattern of P and G and, for every entry the runtime
// writes, its position in the CSC value arrays (the layout tables).
#pragma once
#include <vector>
#include "qp/qp_problem.hpp"
#include "spec/spec.hpp"

namespace trajgen {

// Local variables of one segment row (segment i joins P_{i-1} to P_i):
// P_{i-2} (3), P_{i-1} (3), P_i (3), v_{i-1}, v_i, then the segment slack.
inline constexpr int kSegmentLocals = 12;
// Rows per segment: gamma lo/hi, a lo/hi, omega_gamma lo/hi, omega_psi lo/hi.
inline constexpr int kSegmentRows = 8;
// Local variables of a spacing row: P_{i-1}, P_i, P_{i+1}, slack.
inline constexpr int kSpacingLocals = 10;
// Local variables of a clearance row: x_i, y_i, z_i, slack of point i, t_i.
inline constexpr int kClearanceLocals = 5;
// Local variables of a segment clearance row (segment i, its minimum over
// the straight segment): P_{i-1} (3), P_i (3), t_{i-1}, t_i, segment slack.
inline constexpr int kSegmentClearanceLocals = 9;
// Local variables of a time equation t_i - t_{i-1} = dt_i (Eq. 13):
// P_{i-1}, P_i, v_{i-1}, v_i, t_{i-1}, t_i.
inline constexpr int kTimeLocals = 10;

// Where each local variable of a row family sits (a point's x y z take three
// places from its offset); the runtime writes the rows by these offsets,
// emitted as TG_<FAMILY>_L_<NAME> in tg_layout.h.
struct LocalOffset {
  const char* name;
  int offset;
};
namespace clearance_local {
inline constexpr int kPoint = 0, kSlack = 3, kTime = 4;
}
namespace segment_clearance_local {
inline constexpr int kFrom = 0, kTo = 3, kTimeFrom = 6, kTimeTo = 7, kSlack = 8;
}
namespace segment_local {
inline constexpr int kPrev2 = 0, kPrev = 3, kCur = 6, kSpeedPrev = 9, kSpeedCur = 10, kSlack = 11;
}
namespace spacing_local {
inline constexpr int kPrev = 0, kCur = 3, kNext = 6, kSlack = 9;
}
namespace time_local {
inline constexpr int kPrev = 0, kCur = 3, kSpeedPrev = 6, kSpeedCur = 7, kTimePrev = 8, kTimeCur = 9;
}

struct ScpStructure {
  int points = 0;    // N
  int capacity = 0;  // obstacles a scenario may hold (checked by the runtime, no rows)
  int slots = 0;     // clearance rows per point: the runtime assigns obstacles to them
  int segment_slots = 0;  // clearance rows per segment, assigned the same way
  QpPattern pattern;

  // Variable offsets: 4 per point (x y z v), then slacks, then times t_i.
  // A holds the N linearised time equations (so moving obstacles see how
  // every point and speed moves t_i, with a banded pattern).
  int slack_clearance = 0;  // N slacks, one per point
  int slack_segment = 0;    // N+1 slacks, one per segment
  int slack_spacing = 0;    // N slacks, one per spacing equation
  int time = 0;             // N times t_1..t_N, after the slacks
  // Row offsets in G.
  int row_clearance = 0;  // N * slots, point-major
  int row_segment_clearance = 0;  // (N+1) * segment_slots, segment-major
  int row_segment = 0;    // (N+1) * kSegmentRows
  int row_spacing = 0;    // N * 2 (+c, -c)
  int row_slack = 0;      // one "-s <= 0" per slack
  int row_lower = 0;      // 4N "-w <= -lo"
  int row_upper = 0;      // 4N "w <= hi"

  // Positions in the G value array; -1 where the local variable is fixed data
  // (P_0, P_{N+1}, v_0) or absent. Duplicate positions (v_{N+1} := v_N) must
  // be accumulated by the writer.
  std::vector<int> clearance_pos;  // [N][slots][kClearanceLocals]
  std::vector<int> segment_clearance_pos;  // [N+1][segment_slots][kSegmentClearanceLocals]
  std::vector<int> segment_pos;    // [N+1][kSegmentRows][kSegmentLocals]
  std::vector<int> spacing_pos;    // [N][2][kSpacingLocals]
  std::vector<int> slack_pos;      // [n_slacks]
  std::vector<int> time_pos;       // [N][kTimeLocals], positions in the A value array
  std::vector<int> lower_pos;      // [4N]
  std::vector<int> upper_pos;      // [4N]
  // Positions in the P value array (upper triangle).
  std::vector<int> p_diag_pos;     // [n]
  std::vector<int> p_chain_pos;    // [N-1][3]: (coord c of P_i, coord c of P_{i+1})
  std::vector<int> p_block_pos;    // [N][3][3]: positional block of point i (symmetric)

  int n_slacks() const { return 3 * points + 1; }
  // QP variable of coordinate c (0..3: x y z v) of point k, -1 where the
  // point is fixed data (P_0, P_{N+1}) or outside 0..N+1; v_{N+1} := v_N.
  int variable(int k, int c) const {
    if (c == 3 && k == points + 1) k = points;
    if (k < 1 || k > points) return -1;
    return 4 * (k - 1) + c;
  }
  // QP variable of t_k (k = 1..N), -1 for t_0 (fixed) or outside.
  int time_variable(int k) const { return k >= 1 && k <= points ? time + (k - 1) : -1; }
};

ScpStructure build_scp_structure(const Spec& spec);

}  // namespace trajgen
