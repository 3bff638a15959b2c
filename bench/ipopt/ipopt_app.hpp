// One Ipopt solve of any TNLP with the peer's options (shared by the
// geometric NLP and the collocated OCP, so both are solved alike).
#pragma once
#include <string>
#include <vector>

#include <IpSmartPtr.hpp>
#include <IpTNLP.hpp>

namespace trajgen::ipopt {

struct IpoptOption {
  std::string name, value;  // value parsed as int, then number, else string
};

// Options: tol 1e-8, constr_viol_tol 1e-8 (below the checker's 1e-6),
// max_iter 3000, mumps, exact Hessian, silent. `overrides` are set after.
const std::vector<IpoptOption>& default_ipopt_options();

struct TnlpRun {
  int return_code = 0;      // Ipopt::ApplicationReturnStatus
  std::string status_word;  // e.g. "Solve_Succeeded"
  int iterations = 0;
  double solve_time_s = 0;  // wall time of OptimizeTNLP alone
};

// The defaults, then `overrides`; on a zeroed stack with Ipopt's random
// stream reset (zeroed_stack.hpp), timed around OptimizeTNLP alone.
TnlpRun optimize_tnlp(const Ipopt::SmartPtr<Ipopt::TNLP>& problem, const std::vector<IpoptOption>& overrides);

std::string ipopt_status_word(int return_code);

}  // namespace trajgen::ipopt
