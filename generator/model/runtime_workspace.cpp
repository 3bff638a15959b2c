#include "model/runtime_workspace.hpp"

#include <algorithm>

#include "tg_corridor.h"

namespace trajgen {
namespace {

// A C struct laid out field by field: each field starts at a multiple of its
// alignment, the whole is padded to the largest alignment.
class StructLayout {
 public:
  void add(long long bytes, long long alignment) {
    size_ = (size_ + alignment - 1) / alignment * alignment + bytes;
    alignment_ = std::max(alignment_, alignment);
  }
  void doubles(long long count) { add(8 * count, 8); }
  void ints(long long count) { add(4 * count, 4); }
  long long size() const { return (size_ + alignment_ - 1) / alignment_ * alignment_; }

 private:
  long long size_ = 0, alignment_ = 1;
};

// C99 has no zero-length arrays: the emitted code gives a zero count one element.
long long at_least_one(long long count) { return std::max(count, 1LL); }

}  // namespace

long long runtime_workspace_bytes(const ScpStructure& st, long long qp_workspace_bytes) {
  const QpPattern& qp = st.pattern;
  const long long N = st.points, nt = N + 2;
  // tg_qp_data: P q A b G h, all doubles
  const long long data = 8 * (at_least_one(qp.P.nnz()) + at_least_one(qp.n) + at_least_one(qp.A.nnz()) +
                              at_least_one(qp.p) + at_least_one(qp.G.nnz()) + at_least_one(qp.m));
  constexpr long long kQpSettings = 64;  // int, 6 doubles, 2 ints
  constexpr long long kPoint = 13 * 8;   // tg_point: 13 doubles
  constexpr long long kStartShapes = 21; // TG_START_SHAPES of tg_scp.c
  constexpr long long kFlownScratch = 9 * (64 + 1);  // TG_FLOWN_SCRATCH_DOUBLES of tg_flown_path.h
  // The union of tg_qp_workspace and, over its private part (from
  // TG_QP_SCRATCH_OFFSET: after x y z s, doubles), the loop's scratch
  // between solves (tg_scp_scratch).
  StructLayout scratch;
  scratch.doubles(2 * at_least_one(qp.m));  // row_lin, row_true
  scratch.doubles(at_least_one(qp.n));      // scratch_x
  scratch.doubles(nt);                      // t_keep
  scratch.add(kPoint * nt, 8);              // check_points
  scratch.doubles(kFlownScratch);           // flown (tg_flown_path.h)
  StructLayout corridor;                    // corridor (tg_corridor_scratch)
  corridor.doubles(4 * TG_CORRIDOR_CELLS);  // cost, time
  corridor.add((TG_CORRIDOR_LAYERS + 1) * TG_CORRIDOR_CELLS, 1);  // move
  corridor.doubles(6);                      // box_lo, box_hi
  scratch.add(corridor.size(), 8);
  scratch.doubles(3 * TG_CORRIDOR_CORNERS); // corners
  scratch.doubles(3 * at_least_one(st.capacity));  // corridor_reach
  const long long results = 8 * (at_least_one(qp.n) + at_least_one(qp.p) + 2 * at_least_one(qp.m));
  StructLayout region;
  region.add(std::max(qp_workspace_bytes, results + scratch.size()), 8);
  StructLayout s;
  s.add(region.size(), 8);       // u: qp, between_solves
  s.add(data, 8);                // data
  s.add(kQpSettings, 8);         // qp_settings
  for (int k = 0; k < 4; ++k) {  // pts/v, tpts/tv, bpts/bv, fpts/fv
    s.doubles(3 * nt);
    s.doubles(nt);
  }
  for (int k = 0; k < 2; ++k) s.doubles(nt);  // t, scratch_t
  s.ints(kStartShapes);          // shape_order
  s.doubles(N);                  // lambda
  s.doubles(N);                  // lambda_prev
  s.ints(N * at_least_one(st.slots));      // slot_obstacle
  s.ints((N + 1) * at_least_one(st.segment_slots));  // segment_slot_obstacle
  s.doubles(at_least_one(st.capacity));    // obs_h
  s.doubles(3 * at_least_one(st.capacity));  // obs_gh
  s.doubles(at_least_one(st.capacity));    // obs_tau
  s.doubles(at_least_one(st.capacity));    // obs_level
  s.doubles(at_least_one(st.capacity));    // slot_margin
  s.add(at_least_one(st.capacity), 1);     // slot_class
  s.doubles(at_least_one(st.capacity));    // flown_h
  s.doubles(at_least_one(st.capacity));    // level_extra
  s.doubles(3 * nt);                       // rpts
  s.doubles(nt);                           // rv
  s.ints(3);                     // qp_budget, qp_max_per_solve, budget_spent
  return s.size();
}

}  // namespace trajgen
