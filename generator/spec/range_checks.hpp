// One-line range checks shared by the spec and scenario validators. Each is
// written so that NaN fails it, and throws InputError "<path>: <reason>".
#pragma once
#include <string>

namespace trajgen {

void require_finite(double value, const std::string& path);
void require_positive(double value, const std::string& path);                  // > 0
void require_at_least(double value, double lo, const std::string& path);       // >= lo
void require_below(double value, double hi, const std::string& path,
                   const std::string& why);                                     // < hi
void require_within(double value, double lo, double hi, const std::string& path);     // [lo, hi]
void require_strictly_within(double value, double lo, double hi, const std::string& path);  // (lo, hi)
void require_integer_within(int value, int lo, int hi, const std::string& path);

}  // namespace trajgen
