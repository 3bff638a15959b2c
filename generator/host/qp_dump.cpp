#include "host/qp_dump.hpp"

#include <fmt/format.h>

#include "model/scp_structure.hpp"
#include "qp/qp_json.hpp"
#include "spec/trajectory.hpp"

namespace trajgen {

bool is_qp_dump_file(const std::string& name) {
  const std::string prefix = "qp_", suffix = ".json";
  if (name.size() < prefix.size() + 3 + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return false;
  for (std::size_t k = prefix.size(); k < name.size() - suffix.size(); ++k)
    if (name[k] < '0' || name[k] > '9') return false;
  return true;
}

QpDumper::QpDumper(const Spec& spec, const std::filesystem::path& dir)
    : pattern_(build_scp_structure(spec).pattern), dir_(dir) {
  std::filesystem::create_directories(dir_);
}

QpDumper::QpDumper(const Spec& spec) : pattern_(build_scp_structure(spec).pattern) {}

void QpDumper::observe(void* ctx, const double* P, const double* q, const double* A,
                       const double* b, const double* G, const double* h, const double* x,
                       int qp_status) {
  auto* self = static_cast<QpDumper*>(ctx);
  const QpPattern& pat = self->pattern_;
  QpInstance qp;
  qp.pattern = pat;
  qp.P.assign(P, P + pat.P.nnz());
  qp.q.assign(q, q + pat.n);
  qp.A.assign(A, A + pat.A.nnz());
  qp.b.assign(b, b + pat.p);
  qp.G.assign(G, G + pat.G.nnz());
  qp.h.assign(h, h + pat.m);
  ++self->count_;
  if (self->dir_.empty()) {
    self->kept_.push_back(std::move(qp));
    return;
  }
  nlohmann::json j;
  if (qp_status == 0) {  // TG_QP_SOLVED: the solver's answer belongs to the dump
    std::vector<double> xs(x, x + pat.n);
    double objective = 0.0;
    for (int c = 0; c < pat.n; ++c) {
      objective += qp.q[c] * xs[c];
      for (int k = pat.P.colptr[c]; k < pat.P.colptr[c + 1]; ++k) {
        const int r = pat.P.rowind[k];
        const double term = qp.P[k] * xs[r] * xs[c];
        objective += (r == c) ? 0.5 * term : term;  // upper triangle stands for both halves
      }
    }
    j = qp_to_json(qp, &xs, objective);
  } else {
    j = qp_to_json(qp);
  }
  j["qp_status"] = qp_status;
  write_json_atomically((self->dir_ / fmt::format("qp_{:03d}.json", self->count_)).string(), j);
}

}  // namespace trajgen
