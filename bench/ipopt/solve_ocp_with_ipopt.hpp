// Ipopt on the collocated OCP (ocp_nlp.hpp) from a given start, and its
// answer as an OCP trajectory file (docs/benchmarks.md, "The paper's three
// approaches": kind "ocp_lgl", one point per LGL node).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ipopt/ipopt_app.hpp"
#include "ipopt/ocp_nlp.hpp"

namespace trajgen::ipopt {

struct OcpIpoptAnswer {
  TnlpRun run;
  std::vector<double> z;        // Ipopt's final point (empty if it gave none)
  OcpCheck check;               // of z, at 1e-6 and the spec's defect tolerance
  int evaluation_failures = 0;  // points where the functions were not finite
};

// From nlp.start(), with default_ipopt_options(), bound_relax_factor 0 (the
// answer must meet the bounds and the defects unrelaxed), then `overrides`.
OcpIpoptAnswer solve_ocp_with_ipopt(OcpNlp& nlp, const std::vector<IpoptOption>& overrides);

// The OCP trajectory file of an answer: "status" is "feasible" exactly when
// the answer's own check holds, else Ipopt's status word; the original
// controls at every node by Eq. 9 at the node's state (tg_recover_node_controls).
// Non-finite numbers are written as null.
nlohmann::json ocp_trajectory_json(const OcpNlp& nlp, const OcpIpoptAnswer& answer, const std::string& approach);

}  // namespace trajgen::ipopt
