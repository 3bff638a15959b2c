// The bookkeeping every checker of a returned trajectory shares: a summary
// per named check (how many values, how many failed, the worst excess) and
// the list of failures, each with a readable line. Used by the geometric
// verifier (verifier.hpp) and the OCP one (ocp_verifier.hpp).
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>
#include "spec/spec.hpp"

namespace trajgen {

// One failed check. `amount` is by how much it failed, in the units of the
// checked quantity (beyond the bound, or |file - recomputed|).
struct Violation {
  std::string check;     // a name of the checker's list of checks
  int point = -1;        // point (node) index, or segment index i for segment checks
  int obstacle = -1;     // obstacle index for clearance, else -1
  double amount = 0;
  std::string detail;    // one readable line
  // segment_clearance: where and when along the segment the minimum is.
  bool located = false;
  std::array<double, 3> position{};
  double time = 0;
};

struct CheckSummary {
  std::string check;
  int evaluated = 0;     // how many values were checked
  int violated = 0;
  double max_violation = 0;  // largest excess over the bound (0 when all hold)
};

// Collects results check by check into `summary` (one entry per name, in
// the names' order) and `violations`.
class Ledger {
 public:
  Ledger(std::vector<CheckSummary>& summary, std::vector<Violation>& violations,
         const std::vector<std::string>& names, double tolerance);
  // Records one evaluated value whose excess over its limit is `excess`
  // (<= 0 when it holds); fails beyond `tolerance`. NaN fails.
  // Returns true when it failed (the violation is then violations.back()).
  bool record(const std::string& check, double excess, double tolerance, int point, int obstacle,
              const std::string& detail);
  // value within b, to the ledger's tolerance.
  void bound(const std::string& check, int point, double value, Interval b, const char* what);
  // File value against the recomputed one, relative to max(1, |recomputed|).
  void agree(const std::string& check, int point, double file, double recomputed, const char* what);

 private:
  std::vector<CheckSummary>& summary_;
  std::vector<Violation>& violations_;
  std::map<std::string, size_t> index_;
  double tolerance_;
};

}  // namespace trajgen
