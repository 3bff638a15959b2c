// --dump-qp: every SCP subproblem the runtime solves, written as a QP
// instance (formats.md) so any other QP solver can be run on exactly it.
#pragma once
#include <filesystem>

#include "qp/qp_problem.hpp"
#include "spec/spec.hpp"

namespace trajgen {

class QpDumper {
 public:
  QpDumper(const Spec& spec, const std::filesystem::path& dir);
  // tg_qp_observer: ctx is the QpDumper.
  static void observe(void* ctx, const double* P, const double* q, const double* A,
                      const double* b, const double* G, const double* h, const double* x,
                      int qp_status);
  int count() const { return count_; }

 private:
  QpPattern pattern_;
  std::filesystem::path dir_;
  int count_ = 0;
};

}  // namespace trajgen
