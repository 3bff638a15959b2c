// Ipopt's view of GeometricNlp (a TNLP): sizes, bounds, the paper's start,
// callbacks, and the final point.
#pragma once
#include <vector>

#include <IpTNLP.hpp>

#include "ipopt/geometric_nlp.hpp"

namespace trajgen::ipopt {

class IpoptProblem : public Ipopt::TNLP {
 public:
  explicit IpoptProblem(GeometricNlp& nlp) : nlp_(nlp) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda,
              Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
              Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  const std::vector<double>& solution() const { return solution_; }
  double final_objective() const { return final_objective_; }
  int evaluation_failures() const { return evaluation_failures_; }

 private:
  // Evaluates the elements when Ipopt moves to a new point; false if the
  // functions are not finite there (Ipopt then cuts its step back).
  bool update(const Ipopt::Number* x, bool new_x);

  GeometricNlp& nlp_;
  bool valid_ = false;
  int evaluation_failures_ = 0;
  std::vector<double> solution_;
  double final_objective_ = 0;
};

}  // namespace trajgen::ipopt
