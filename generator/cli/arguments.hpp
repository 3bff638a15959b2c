// Minimal argument parsing shared by the subcommands: positionals, options
// with a value (-o FILE) and flags (--help). Unknown options are errors.
#pragma once
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace trajgen {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ParsedArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;  // option -> value
  std::set<std::string> flags;
  bool has(const std::string& name) const { return values.count(name) || flags.count(name); }
  std::string value(const std::string& name, const std::string& fallback = "") const {
    auto it = values.find(name);
    return it == values.end() ? fallback : it->second;
  }
};

// The whole number given to option (fallback when absent), refused with a
// UsageError naming the option unless it is all digits within [lo, hi].
inline long long whole_number(const ParsedArgs& args, const std::string& option, long long fallback,
                              long long lo, long long hi) {
  if (!args.values.count(option)) return fallback;
  const std::string text = args.value(option);
  size_t used = 0;
  long long value = 0;
  try {
    value = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || value < lo || value > hi)
    throw UsageError(option + " takes a whole number from " + std::to_string(lo) + " to " +
                     std::to_string(hi) + " (got '" + text + "')");
  return value;
}

// The real number given to option (fallback when absent), refused with a
// UsageError naming the option unless it is finite and strictly inside (lo, hi).
inline double number_between(const ParsedArgs& args, const std::string& option, double fallback, double lo,
                             double hi) {
  if (!args.values.count(option)) return fallback;
  const std::string text = args.value(option);
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || !(value > lo && value < hi)) {  // also refuses NaN
    std::ostringstream why;
    why << option << " takes a number in (" << lo << ", " << hi << ") (got '" << text << "')";
    throw UsageError(why.str());
  }
  return value;
}

// with_value: options that take a value; flags: options that do not.
inline ParsedArgs parse_args(const std::vector<std::string>& args,
                             const std::set<std::string>& with_value,
                             const std::set<std::string>& flags) {
  ParsedArgs parsed;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 1 && a[0] == '-') {
      if (with_value.count(a)) {
        if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
        parsed.values[a] = args[++i];
      } else if (flags.count(a)) {
        parsed.flags.insert(a);
      } else {
        throw UsageError("unknown option " + a);
      }
    } else {
      parsed.positional.push_back(a);
    }
  }
  return parsed;
}

}  // namespace trajgen
