#include "spec/scenario_frame.hpp"

#include <cmath>

namespace trajgen {

ScenarioFrame::ScenarioFrame(const StateBounds& b) {
  const StateBounds paper{};  // the bounds the paper states its scenarios in (Table 2)
  const Interval* spec_axes[3] = {&b.x, &b.y, &b.z};
  const Interval* paper_axes[3] = {&paper.x, &paper.y, &paper.z};
  for (int a = 0; a < 3; ++a) {
    lo_[a] = spec_axes[a]->lo;
    paper_lo_[a] = paper_axes[a]->lo;
    scale_[a] = (spec_axes[a]->hi - spec_axes[a]->lo) / (paper_axes[a]->hi - paper_axes[a]->lo);
  }
  v_lo_ = b.v.lo, v_hi_ = b.v.hi;
  speed_scale_ = b.v.lo / paper.v.lo;
  time_scale_ = scale_[0] / speed_scale_;
  auto nearest_zero = [](const Interval& i) { return std::fmin(std::fmax(0.0, i.lo), i.hi); };
  gamma0_ = nearest_zero(b.gamma), psi0_ = nearest_zero(b.psi);
}

Scenario ScenarioFrame::endpoints() const {
  Scenario s;
  s.x0 = position(0, 0), s.y0 = position(1, 0), s.z0 = position(2, 10);
  s.v0 = v_lo_, s.gamma0 = gamma0_, s.psi0 = psi0_;
  s.xg = position(0, 100), s.yg = position(1, 0), s.zg = position(2, 10);
  s.y_ref = s.y0, s.z_ref = s.z0;
  return s;
}

}  // namespace trajgen
