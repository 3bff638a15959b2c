#include "qp/c_literals.hpp"

#include <cmath>
#include <stdexcept>
#include <fmt/format.h>

namespace trajgen {

std::string c_double(double value) {
  if (!std::isfinite(value)) throw std::runtime_error(fmt::format("emitting C: {} has no C literal", value));
  std::string s = fmt::format("{}", value);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";  // keep it a double literal
  return s;
}

std::string c_initializer(const std::vector<std::string>& given, int per_row, bool trailing_comma) {
  const std::vector<std::string> items = given.empty() ? std::vector<std::string>{"0"} : given;
  std::string out = "{";
  size_t line = 1;  // columns used on the current line (per_row 0)
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string item = items[i] + (i + 1 < items.size() || trailing_comma ? "," : "");
    if (per_row > 0) {
      out += (i % static_cast<size_t>(per_row) == 0 ? "\n  " : " ") + item;
      continue;
    }
    if (line + item.size() + 1 > 100) {
      out += "\n ";
      line = 1;
    }
    out += " " + item;
    line += item.size() + 1;
  }
  return out + (per_row > 0 ? "\n}" : " }");
}

std::string c_int_array(const std::vector<int>& values, int per_row, bool trailing_comma) {
  std::vector<std::string> items;
  items.reserve(values.size());
  for (int v : values) items.push_back(fmt::format("{}", v));
  return c_initializer(items, per_row, trailing_comma);
}

}  // namespace trajgen
