// --dump-qp: every SCP subproblem the runtime solves, written as a QP
// instance (formats.md) so any other QP solver can be run on exactly it.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "qp/qp_problem.hpp"
#include "spec/spec.hpp"

namespace trajgen {

// Whether name is one of the files a dump writes (qp_NNN.json): a --dump-qp
// folder holding anything else is refused rather than replaced.
bool is_qp_dump_file(const std::string& name);

// With a directory (an empty staging folder, see OutputSet), writes
// DIR/qp_NNN.json per subproblem; without one, keeps the instances in
// memory (for benchmarks).
class QpDumper {
 public:
  QpDumper(const Spec& spec, const std::filesystem::path& dir);
  explicit QpDumper(const Spec& spec);
  // tg_qp_observer: ctx is the QpDumper.
  static void observe(void* ctx, const double* P, const double* q, const double* A,
                      const double* b, const double* G, const double* h, const double* x,
                      int qp_status);
  int count() const { return count_; }
  const std::vector<QpInstance>& instances() const { return kept_; }

 private:
  QpPattern pattern_;
  std::filesystem::path dir_;  // empty: keep in memory
  std::vector<QpInstance> kept_;
  int count_ = 0;
};

}  // namespace trajgen
