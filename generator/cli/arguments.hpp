// Minimal argument parsing shared by the subcommands: positionals, options
// with a value (-o FILE) and flags (--help). Unknown options are errors.
#pragma once
#include <map>
#include <set>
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
