// Ipopt's view of a smooth NLP (a TNLP): sizes, bounds, the start, callbacks,
// and the final point. A template over the NLP class so that the geometric
// NLP (geometric_nlp.hpp) and the collocated OCP (ocp_nlp.hpp) share one
// adapter; the NLP provides variables(), constraints(), variable_bounds(),
// constraint_lower/upper(), start(), set_point(), objective(),
// objective_gradient(), constraint_values(), jacobian_rows/cols/values(),
// hessian_nonzeros/rows/cols/values().
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include <IpTNLP.hpp>

#include "ipopt/geometric_nlp.hpp"

namespace trajgen::ipopt {

template <class Nlp>
class NlpAdapter : public Ipopt::TNLP {
 public:
  explicit NlpAdapter(Nlp& nlp) : nlp_(nlp) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = nlp_.variables();
    m = nlp_.constraints();
    nnz_jac_g = static_cast<Ipopt::Index>(nlp_.jacobian_rows().size());
    nnz_h_lag = nlp_.hessian_nonzeros();
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    nlp_.variable_bounds(x_l, x_u);
    // Ipopt's "infinity" is nlp_upper_bound_inf (1e19 by default).
    for (size_t r = 0; r < nlp_.constraint_lower().size(); ++r) {
      g_l[r] = std::isfinite(nlp_.constraint_lower()[r]) ? nlp_.constraint_lower()[r] : -2e19;
      g_u[r] = std::isfinite(nlp_.constraint_upper()[r]) ? nlp_.constraint_upper()[r] : 2e19;
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    const std::vector<double>& w = nlp_.start();
    std::copy(w.begin(), w.begin() + n, x);
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override {
    if (!update(x, new_x)) return false;
    obj_value = nlp_.objective();
    return std::isfinite(obj_value);
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override {
    if (!update(x, new_x)) return false;
    nlp_.objective_gradient(grad_f);
    return all_finite(grad_f, n);
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index, Ipopt::Number* g) override {
    if (!update(x, new_x)) return false;
    nlp_.constraint_values(g);
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {
      std::copy(nlp_.jacobian_rows().begin(), nlp_.jacobian_rows().end(), iRow);
      std::copy(nlp_.jacobian_cols().begin(), nlp_.jacobian_cols().end(), jCol);
      return true;
    }
    if (!update(x, new_x)) return false;
    nlp_.jacobian_values(values);
    return all_finite(values, nele_jac);
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number* lambda, bool, Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
              Ipopt::Number* values) override {
    if (values == nullptr) {
      std::copy(nlp_.hessian_rows().begin(), nlp_.hessian_rows().end(), iRow);
      std::copy(nlp_.hessian_cols().begin(), nlp_.hessian_cols().end(), jCol);
      return true;
    }
    if (!update(x, new_x)) return false;
    nlp_.hessian_values(obj_factor, lambda, values);
    return all_finite(values, nele_hess);
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    if (x != nullptr) solution_.assign(x, x + n);
    final_objective_ = obj_value;
  }

  const std::vector<double>& solution() const { return solution_; }
  double final_objective() const { return final_objective_; }
  int evaluation_failures() const { return evaluation_failures_; }

 private:
  static bool all_finite(const double* v, Ipopt::Index n) {
    return std::all_of(v, v + n, [](double e) { return std::isfinite(e); });
  }
  // Evaluates the NLP when Ipopt moves to a new point; false if the
  // functions are not finite there (Ipopt then cuts its step back).
  bool update(const Ipopt::Number* x, bool new_x) {
    if (new_x) {
      valid_ = nlp_.set_point(x);
      if (!valid_) ++evaluation_failures_;
    }
    return valid_;
  }

  Nlp& nlp_;
  bool valid_ = false;
  int evaluation_failures_ = 0;
  std::vector<double> solution_;
  double final_objective_ = 0;
};

using IpoptProblem = NlpAdapter<GeometricNlp>;

}  // namespace trajgen::ipopt
