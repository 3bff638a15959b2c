// A trajectory (formats.md, "Trajectory"): what solve writes and check reads.
#pragma once
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

namespace trajgen {

// State at P_i and the controls of the segment that leaves it.
struct TrajectoryPoint {
  double t = 0, x = 0, y = 0, z = 0, v = 0, gamma = 0, psi = 0;
  double a = 0, omega_gamma = 0, omega_psi = 0;
  double thrust = 0, bank = 0, alpha = 0;
};

// The point fields in formats.md order, with their members (an OCP file's
// node rows have the same, spec/ocp_trajectory.hpp).
struct PointField {
  const char* name;
  double TrajectoryPoint::*member;
};
const std::vector<PointField>& trajectory_point_fields();

struct Trajectory {
  std::string status;          // "feasible" claims every constraint to 1e-6
  int iterations = 0;          // SCP iterations
  double solve_time_s = 0;
  double cost = 0;             // J_G of the returned points
  std::vector<TrajectoryPoint> points;  // P_0 ... P_{N+1}
  nlohmann::json extra = nlohmann::json::object();  // further fields, written as they are
};

// Non-finite numbers are dumped as null (JSON has no NaN); extra fields never
// override the required ones.
nlohmann::json trajectory_to_json(const Trajectory& t);
// Reads what formats.md requires (null numbers read as NaN), ignores unknown
// fields in points and keeps unknown top-level ones in extra; throws InputError.
Trajectory parse_trajectory(const nlohmann::json& j);
Trajectory load_trajectory(const std::string& path);
// Writes to a temporary file beside path and renames it, so a failed write
// leaves nothing half-written.
void write_json_atomically(const std::string& path, const nlohmann::json& j);

}  // namespace trajgen
