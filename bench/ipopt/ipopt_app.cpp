#include "ipopt/ipopt_app.hpp"

#include <chrono>
#include <regex>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpUtils.hpp>

#include "ipopt/zeroed_stack.hpp"

namespace trajgen::ipopt {

std::string ipopt_status_word(int code) {
  switch (static_cast<Ipopt::ApplicationReturnStatus>(code)) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Ipopt_status_" + std::to_string(code);
}

namespace {

void set_option(Ipopt::IpoptApplication& app, const IpoptOption& o) {
  static const std::regex integer("[-+]?[0-9]+"), number("[-+]?[0-9.]+([eE][-+]?[0-9]+)?");
  if (std::regex_match(o.value, integer))
    app.Options()->SetIntegerValue(o.name, std::stoi(o.value));
  else if (std::regex_match(o.value, number))
    app.Options()->SetNumericValue(o.name, std::stod(o.value));
  else
    app.Options()->SetStringValue(o.name, o.value);
}

}  // namespace

const std::vector<IpoptOption>& default_ipopt_options() {
  static const std::vector<IpoptOption> defaults = {
      {"tol", "1e-8"},          {"constr_viol_tol", "1e-8"}, {"max_iter", "3000"},
      {"linear_solver", "mumps"}, {"print_level", "0"},      {"hessian_approximation", "exact"},
      {"sb", "yes"}};
  return defaults;
}

TnlpRun optimize_tnlp(const Ipopt::SmartPtr<Ipopt::TNLP>& problem, const std::vector<IpoptOption>& overrides) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  for (const auto& o : default_ipopt_options()) set_option(*app, o);
  for (const auto& o : overrides) set_option(*app, o);

  TnlpRun run;
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  run_on_zeroed_stack([&] {
    status = app->Initialize();
    if (status != Ipopt::Solve_Succeeded) return;
    // Ipopt draws from one process-wide random stream (IpRandom01); reset it
    // so that a scenario's answer does not depend on the solves before it.
    Ipopt::IpResetRandom01();
    const auto t0 = std::chrono::steady_clock::now();
    status = app->OptimizeTNLP(problem);
    const auto t1 = std::chrono::steady_clock::now();
    run.solve_time_s = std::chrono::duration<double>(t1 - t0).count();
  });
  run.return_code = static_cast<int>(status);
  run.status_word = ipopt_status_word(run.return_code);
  if (Ipopt::IsValid(app->Statistics())) run.iterations = app->Statistics()->IterationCount();
  return run;
}

}  // namespace trajgen::ipopt
