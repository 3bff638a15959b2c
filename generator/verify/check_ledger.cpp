#include "verify/check_ledger.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>

namespace trajgen {

Ledger::Ledger(std::vector<CheckSummary>& summary, std::vector<Violation>& violations,
               const std::vector<std::string>& names, double tolerance)
    : summary_(summary), violations_(violations), tolerance_(tolerance) {
  for (const auto& name : names) {
    index_[name] = summary_.size();
    summary_.push_back({name});
  }
}

bool Ledger::record(const std::string& check, double excess, double tolerance, int point, int obstacle,
                    const std::string& detail) {
  CheckSummary& s = summary_[index_.at(check)];
  ++s.evaluated;
  const bool bad = !(excess <= tolerance);
  const double amount = std::isnan(excess) ? std::numeric_limits<double>::infinity() : excess;
  s.max_violation = std::max(s.max_violation, std::max(0.0, amount));
  if (bad) {
    ++s.violated;
    violations_.push_back({check, point, obstacle, amount, detail});
  }
  return bad;
}

void Ledger::bound(const std::string& check, int point, double value, Interval b, const char* what) {
  const double excess = std::max(b.lo - value, value - b.hi);
  record(check, std::isnan(value) ? NAN : excess, tolerance_, point, -1,
         fmt::format("{} = {} outside [{}, {}] by {:.3g}", what, value, b.lo, b.hi, excess));
}

void Ledger::agree(const std::string& check, int point, double file, double recomputed, const char* what) {
  const double diff = std::fabs(file - recomputed);
  const double excess = diff / std::max(1.0, std::fabs(recomputed));
  record(check, std::isnan(file) ? NAN : excess, tolerance_, point, -1,
         fmt::format("file {} = {}, recomputed {} (differs by {:.3g})", what, file, recomputed, diff));
}

}  // namespace trajgen
