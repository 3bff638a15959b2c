// The problem spec: everything fixed at generation time (problems/*.json).
// Parsed and validated by load_spec(); every other part of the host tool
// reads only this struct, never the JSON.
#pragma once
#include <string>
#include <nlohmann/json.hpp>

#include "common/input_error.hpp"  // what a bad spec throws

namespace trajgen {

// A closed interval [lo, hi].
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

// Aircraft data of problem.md Sec. 1 (Tables 1-3).
struct Vehicle {
  double mass = 0.553;               // M, kg
  double air_density = 1.225;        // rho, kg/m^3
  double wing_area = 0.2135;         // S, m^2
  double gravity = 9.81;             // g, m/s^2
  double cd0 = 0.03;                 // C_D0
  double wingspan = 1.37;            // b, m
  double oswald_efficiency = 0.8043; // e
  double cl_alpha = 4.2;             // C_L_alpha, 1/rad
  double aspect_ratio() const { return wingspan * wingspan / wing_area; }
  double induced_drag_factor() const;  // K = 1/(pi A e)
};

struct StateBounds {
  Interval x{-1, 110}, y{-50, 50}, z{0, 50};
  Interval v{8, 12};
  Interval gamma{-0.7853981633974483, 0.7853981633974483};
  Interval psi{-3.141592653589793, 3.141592653589793};
};

// Bounds on the original controls; Table 4 needs alpha.lo = 0,
// a symmetric bank interval and thrust.lo = 0 (validated).
struct ControlBounds {
  Interval alpha{0, 0.2617993877991494};   // rad
  Interval bank{-0.7853981633974483, 0.7853981633974483};
  Interval thrust{0, 3.7975};              // N
};

// Table 6.
struct Weights {
  double kappa = 0.7;       // spacing, on delta s_i^2
  double beta = 0.1;        // lateral, on (y - y_d)^2
  double eta = 0.1;         // vertical, on (z - z_d)^2
  double robustness = 0.1;  // w of Eq. 7
};

// Interior-point settings baked into the emitted solver's defaults.
struct QpSettings {
  int max_iterations = 40;
  double tolerance = 1e-9;   // relative residual and gap tolerance
};

// Sequential convex programming settings (runtime defaults).
struct ScpSettings {
  int max_iterations = 90;  // problems/ascent_n30.json's (60 before the corridor start: docs/scp_subproblem.md)
  double trust_radius = 10.0;      // initial, metres (speeds use the same number in m/s)
  double penalty = 1000.0;         // exact-penalty weight on constraint violation
  double tolerance = 1e-7;         // feasibility target (below formats.md's 1e-6)
};

struct Spec {
  std::string name;            // C identifier; names generated/<name>/
  int points = 30;             // N, intermediate points
  int obstacle_capacity = 20;  // most obstacles a scenario may hold (storage only)
  int obstacle_slots = 4;      // clearance rows per point in the emitted QP (docs/scp_subproblem.md)
  int segment_slots = 2;       // clearance rows per segment (its minimum between the points), 0: none
  Vehicle vehicle;
  StateBounds state_bounds;
  ControlBounds control_bounds;
  Weights weights;
  double clearance = 0.7;      // epsilon_s of Eq. 21
  double standoff = 0.0;       // metres from every body h >= the clearance level must also keep (0: the paper)
  double turn_margin = 0.4;    // epsilon_c of Table 4
  QpSettings qp;
  ScpSettings scp;
};

// Sane limits of the validator (docs/spec.md).
constexpr int kMaxPoints = 200;
constexpr int kMaxObstacleCapacity = 1000;  // the scenario limit
constexpr int kMaxObstacleSlots = 32;
constexpr double kMaxStandoff = 100.0;  // metres
constexpr int kMaxSolverIterations = 1000;  // for qp.max_iterations and scp.max_iterations

// Which problem family a spec describes, from its optional top-level "kind"
// (the one field with a default: specs written before there were two kinds
// have none): absent or "geometric" -> this file's geometric problem;
// "ocp_lgl" -> the LGL-collocated optimal-control problem (spec/ocp_spec.hpp,
// docs/ocp.md). Anything else, or a kind that is not a string, is an
// InputError "kind: ...". A JSON value that is not an object is "geometric"
// here, so that its parser reports it.
enum class SpecKind { geometric, ocp_lgl };
SpecKind spec_kind(const nlohmann::json& j);
// The kind of a spec file (its read errors prefixed with the path).
SpecKind load_spec_kind(const std::string& path);

// Parse and validate; throws InputError naming the first bad field. A spec
// of another kind is refused with "kind: ..." (the geometric commands cannot
// use it).
// Every field of the JSON is required (docs/spec.md): flight code must not
// depend on a default nobody wrote down.
Spec parse_spec(const nlohmann::json& j);
// Also reports unreadable / non-JSON files and duplicate keys; the message
// is then prefixed with the file path: "<path>: <field>: <reason>".
Spec load_spec(const std::string& path);
nlohmann::json spec_to_json(const Spec& s);

// The range checks of parse_spec on a struct built in C++ (refuses NaN/Inf
// too); throws InputError naming the field as its JSON path.
void validate_spec(const Spec& s);

// Table 4 needs turn_margin < min over the state bounds of g cos(gamma) / v,
// so that the lower omega_gamma bound stays below zero ...
double turn_margin_gravity_limit(const Spec& s);
// ... and turn_margin < alpha_max cos(bank_max) rho v S C_Lalpha / (2M) at
// v = v.lo, so that the omega_gamma interval is not empty.
double turn_margin_lift_limit(const Spec& s);

}  // namespace trajgen
