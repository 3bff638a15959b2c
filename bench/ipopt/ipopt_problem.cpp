#include "ipopt/ipopt_problem.hpp"

#include <algorithm>
#include <cmath>

namespace trajgen::ipopt {

bool IpoptProblem::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = nlp_.variables();
  m = nlp_.constraints();
  nnz_jac_g = static_cast<Ipopt::Index>(nlp_.jacobian_rows().size());
  nnz_h_lag = nlp_.hessian_nonzeros();
  index_style = C_STYLE;
  return true;
}

bool IpoptProblem::get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                   Ipopt::Index, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  nlp_.variable_bounds(x_l, x_u);
  // Ipopt's "infinity" is nlp_upper_bound_inf (1e19 by default).
  for (size_t r = 0; r < nlp_.constraint_lower().size(); ++r) {
    g_l[r] = std::isfinite(nlp_.constraint_lower()[r]) ? nlp_.constraint_lower()[r] : -2e19;
    g_u[r] = std::isfinite(nlp_.constraint_upper()[r]) ? nlp_.constraint_upper()[r] : 2e19;
  }
  return true;
}

bool IpoptProblem::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                      Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool init_lambda,
                                      Ipopt::Number*) {
  if (!init_x || init_z || init_lambda) return false;
  const std::vector<double>& w = nlp_.start();
  std::copy(w.begin(), w.begin() + n, x);
  return true;
}

bool IpoptProblem::update(const Ipopt::Number* x, bool new_x) {
  if (new_x) {
    valid_ = nlp_.set_point(x);
    if (!valid_) ++evaluation_failures_;
  }
  return valid_;
}

bool IpoptProblem::eval_f(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) {
  if (!update(x, new_x)) return false;
  obj_value = nlp_.objective();
  return std::isfinite(obj_value);
}

bool IpoptProblem::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                               Ipopt::Number* grad_f) {
  if (!update(x, new_x)) return false;
  nlp_.objective_gradient(grad_f);
  return std::all_of(grad_f, grad_f + n, [](double v) { return std::isfinite(v); });
}

bool IpoptProblem::eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                          Ipopt::Number* g) {
  if (!update(x, new_x)) return false;
  nlp_.constraint_values(g);
  return true;
}

bool IpoptProblem::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                              Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                              Ipopt::Number* values) {
  if (values == nullptr) {
    std::copy(nlp_.jacobian_rows().begin(), nlp_.jacobian_rows().end(), iRow);
    std::copy(nlp_.jacobian_cols().begin(), nlp_.jacobian_cols().end(), jCol);
    return true;
  }
  if (!update(x, new_x)) return false;
  nlp_.jacobian_values(values);
  return std::all_of(values, values + nele_jac, [](double v) { return std::isfinite(v); });
}

bool IpoptProblem::eval_h(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                          Ipopt::Number obj_factor, Ipopt::Index, const Ipopt::Number* lambda,
                          bool, Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
                          Ipopt::Number* values) {
  if (values == nullptr) {
    std::copy(nlp_.hessian_rows().begin(), nlp_.hessian_rows().end(), iRow);
    std::copy(nlp_.hessian_cols().begin(), nlp_.hessian_cols().end(), jCol);
    return true;
  }
  if (!update(x, new_x)) return false;
  nlp_.hessian_values(obj_factor, lambda, values);
  return std::all_of(values, values + nele_hess, [](double v) { return std::isfinite(v); });
}

void IpoptProblem::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                                     const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                                     const Ipopt::Number*, const Ipopt::Number*,
                                     Ipopt::Number obj_value, const Ipopt::IpoptData*,
                                     Ipopt::IpoptCalculatedQuantities*) {
  if (x != nullptr) solution_.assign(x, x + n);
  final_objective_ = obj_value;
}

}  // namespace trajgen::ipopt
