#include "verify/flown_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>

#include "verify/kinematics.hpp"
#include "verify/rk45.hpp"

namespace trajgen {

std::string FlownPath::judgement() const {
  if (!computed && breakdown_segment < 0) return "flown: not computed";
  if (!computed) {
    const std::string broke = fmt::format("Eq. 1 breaks down at t = {:.6g} s (segment {})", breakdown_time,
                                          breakdown_segment);
    if (enters)
      return fmt::format("flown: enters obstacle {} at t = {:.6g} s (segment {}), then {}; deepest h until then "
                         "{:.6g} in obstacle {}", entry_obstacle, entry_time, entry_segment, broke, min_h, min_obstacle);
    return fmt::format("flown: not computed ({}; clear until then)", broke);
  }
  if (enters)
    return fmt::format("flown: enters obstacle {} at t = {:.6g} s (segment {}); deepest h = {:.6g} in obstacle {} "
                       "at t = {:.6g} s (segment {})",
                       entry_obstacle, entry_time, entry_segment, min_h, min_obstacle, min_time, min_segment);
  if (pairs == 0) return "flown: clear (no obstacle)";
  if (!min_exact) return fmt::format("flown: clear (min h > {:g}: every pair nearer was screened as far)", screen_level);
  return fmt::format("flown: clear (min h = {:.6g}, obstacle {}, segment {}, t = {:.6g} s)", min_h, min_obstacle,
                     min_segment, min_time);
}

namespace {

// The flown path over one segment [ta, tb], from the RK45's accepted steps.
class FlownSegment {
 public:
  FlownSegment(const std::vector<Rk45Step>& steps, double ta, double tb) : steps_(steps), ta_(ta), tb_(tb) {}
  Rk45State state_at(double t) const {
    // The last step starting at or before t.
    auto it = std::upper_bound(steps_.begin(), steps_.end(), t,
                               [](double value, const Rk45Step& s) { return value < s.t0; });
    const Rk45Step& s = it == steps_.begin() ? steps_.front() : *(it - 1);
    return s.state_at(t);
  }
  Vec3 position_at(double t) const {
    const Rk45State y = state_at(t);
    return {y[0], y[1], y[2]};
  }
  double ta() const { return ta_; }
  double tb() const { return tb_; }

 private:
  const std::vector<Rk45Step>& steps_;
  double ta_, tb_;
};

// Clearance of the flown path over segment i against every obstacle.
void analyse_flown_segment(double screen_clearance, const Scenario& sc, const FlownSegment& f, int i, FlownPath& flown) {
  const double ta = f.ta(), tb = f.tb();
  // Box of the densely sampled positions, widened by the distance flown
  // between two samples (speed x spacing, with room for the speed to change).
  const int m = kSegmentSamples;
  Box box{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
  double speed = 0;
  for (int s = 0; s <= m; ++s) {
    const Rk45State y = f.state_at(s == m ? tb : ta + (tb - ta) * s / m);
    for (int c = 0; c < 3; ++c) {
      box.lo[c] = std::min(box.lo[c], y[c]);
      box.hi[c] = std::max(box.hi[c], y[c]);
    }
    speed = std::max(speed, std::fabs(y[3]));
  }
  const double widen = 2.0 * speed * (tb - ta) / m + 1e-6;
  for (int c = 0; c < 3; ++c) { box.lo[c] -= widen; box.hi[c] += widen; }
  for (size_t j = 0; j < sc.obstacles.size(); ++j) {
    const Obstacle& o = sc.obstacles[j];
    ++flown.pairs;
    if (screen_far(o, box, ta, tb, screen_clearance + kSegmentScreenMargin)) { ++flown.pairs_screened; continue; }
    const ObstacleTrack track(o);
    const auto h = [&](double t) { return obstacle_log_distance(o, track.at(t), f.position_at(t)); };
    const IntervalMinimum mm = minimise_on_interval(h, ta, tb, m);
    if (!std::isnan(flown.min_h) && !(mm.value >= flown.min_h)) {  // a NaN wins and stays
      flown.min_h = mm.value;
      flown.min_segment = i;
      flown.min_obstacle = static_cast<int>(j);
      flown.min_time = mm.at;
      flown.min_position = f.position_at(mm.at);
    }
    if (!(mm.value < 0.0)) continue;
    // First entry into the body on this segment: the first grid value below
    // 0 between ta and the minimum, then bisection on h = 0.
    double before = ta, after = mm.at;
    if (h(ta) < 0.0) {
      after = ta;
    } else {
      for (int s = 1; s <= m; ++s) {
        const double t = ta + (mm.at - ta) * s / m;
        if (h(t) < 0.0) { after = t; break; }
        before = t;
      }
      for (int it = 0; it < 60 && after - before > 1e-12 * (1.0 + std::fabs(after)); ++it) {
        const double mid = 0.5 * (before + after);
        (h(mid) < 0.0 ? after : before) = mid;
      }
    }
    if (!flown.enters || after < flown.entry_time) {
      flown.enters = true;
      flown.entry_time = after;
      flown.entry_segment = i;
      flown.entry_obstacle = static_cast<int>(j);
    }
  }
}

}  // namespace

void fly_plan(const FlightModel& model, const Scenario& sc, double screen_clearance, const FlightPlan& plan,
              Flyability& fly, FlownPath& flown) {
  const std::vector<double>& t = plan.t;
  const int n_total = static_cast<int>(t.size());
  Rk45State state{sc.x0, sc.y0, sc.z0, sc.v0, sc.gamma0, sc.psi0};
  fly = Flyability{};
  fly.deviation.assign(n_total, 0.0);
  fly.computed = true;
  fly.integration_ok = true;
  flown = FlownPath{};
  flown.min_h = std::numeric_limits<double>::infinity();
  double sum = 0;
  std::vector<Rk45Step> steps;
  const Rk45StepObserver keep = [&](const Rk45Step& step) { steps.push_back(step); };
  for (int i = 1; i < n_total; ++i) {
    const Rk45Rhs rhs = [&](double time, const Rk45State& y) { return model.derivative(y, plan.controls(i, time)); };
    steps.clear();
    const Rk45State start = state;
    const Rk45Result r = integrate_rk45(rhs, t[i - 1], t[i], state, {}, keep);
    if (!r.ok) {
      // Eq. 1 broke down (typically the flown path turned vertical: cos gamma
      // -> 0 in the heading equation). What was flown until then still counts.
      fly.integration_ok = false;
      flown.breakdown_segment = i;
      flown.breakdown_time = steps.empty() ? t[i - 1] : steps.back().t0 + steps.back().h;
      if (!steps.empty())
        analyse_flown_segment(screen_clearance, sc, FlownSegment(steps, t[i - 1], flown.breakdown_time), i, flown);
      break;
    }
    if (steps.empty()) {  // a zero-length interval: the state does not move
      Rk45Step still;
      still.t0 = t[i - 1];
      still.coef[0] = start;
      steps.push_back(still);
    }
    const FlownSegment f(steps, t[i - 1], t[i]);
    analyse_flown_segment(screen_clearance, sc, f, i, flown);
    for (int s = 0; s < 16; ++s) {
      const double ts = t[i - 1] + (t[i] - t[i - 1]) * s / 16;
      const Vec3 p = f.position_at(ts);
      flown.track.push_back({ts, p[0], p[1], p[2]});
    }
    if (i == n_total - 1) flown.track.push_back({t[i], state[0], state[1], state[2]});
    const auto& p = plan.position[i];
    const double d = std::sqrt((state[0] - p[0]) * (state[0] - p[0]) + (state[1] - p[1]) * (state[1] - p[1]) +
                               (state[2] - p[2]) * (state[2] - p[2]));
    fly.deviation[i] = d;
    sum += d;
    if (d > fly.max_deviation) { fly.max_deviation = d; fly.max_deviation_point = i; }
  }
  fly.final_time = t.back();
  fly.computed = fly.integration_ok;
  if (fly.integration_ok) fly.mean_deviation = sum / (n_total - 1);
  flown.computed = fly.integration_ok;
  flown.screen_level = screen_clearance + kSegmentScreenMargin;
  flown.min_exact = flown.pairs_screened == 0 || !(flown.min_h > flown.screen_level);
  if (!flown.min_exact) {
    flown.min_h = flown.screen_level;
    flown.min_segment = flown.min_obstacle = -1;
  }
  if (!flown.computed) flown.track.clear();
  if (!flown.computed && !flown.enters) flown.min_h = std::numeric_limits<double>::infinity();
}

}  // namespace trajgen
