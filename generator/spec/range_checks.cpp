#include "spec/range_checks.hpp"

#include <cmath>
#include <fmt/format.h>
#include "spec/spec.hpp"

namespace trajgen {

void require_finite(double value, const std::string& path) {
  if (!std::isfinite(value)) throw InputError(fmt::format("{}: must be finite (got {})", path, value));
}

void require_positive(double value, const std::string& path) {
  require_finite(value, path);
  if (!(value > 0)) throw InputError(fmt::format("{}: must be > 0 (got {})", path, value));
}

void require_at_least(double value, double lo, const std::string& path) {
  require_finite(value, path);
  if (!(value >= lo)) throw InputError(fmt::format("{}: must be >= {} (got {})", path, lo, value));
}

void require_below(double value, double hi, const std::string& path, const std::string& why) {
  require_finite(value, path);
  if (!(value < hi)) throw InputError(fmt::format("{}: must be < {} {} (got {})", path, hi, why, value));
}

void require_within(double value, double lo, double hi, const std::string& path) {
  require_finite(value, path);
  if (!(value >= lo && value <= hi))
    throw InputError(fmt::format("{}: must be within [{}, {}] (got {})", path, lo, hi, value));
}

void require_strictly_within(double value, double lo, double hi, const std::string& path) {
  require_finite(value, path);
  if (!(value > lo && value < hi))
    throw InputError(fmt::format("{}: must be within ({}, {}), ends excluded (got {})", path, lo, hi, value));
}

void require_integer_within(int value, int lo, int hi, const std::string& path) {
  if (value < lo || value > hi)
    throw InputError(fmt::format("{}: must be an integer from {} to {} (got {})", path, lo, hi, value));
}

}  // namespace trajgen
