#include "spec/json_reader.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <fmt/format.h>

namespace trajgen {

std::string printable_key(const std::string& key) {
  constexpr std::size_t kShown = 60;  // characters
  std::string out;
  std::size_t i = 0;
  for (std::size_t shown = 0; i < key.size() && shown < kShown; ++shown) {
    const unsigned char c = static_cast<unsigned char>(key[i]);
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\u{:04x}", c);
    } else {
      // One whole UTF-8 character (lead byte and its continuation bytes).
      std::size_t end = i + 1;
      while (end < key.size() && (static_cast<unsigned char>(key[end]) & 0xC0) == 0x80) ++end;
      out.append(key, i, end - i);
      i = end;
      continue;
    }
    ++i;
  }
  if (i < key.size()) out += fmt::format("\xE2\x80\xA6({} bytes)", key.size());
  return out;
}

std::string field_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? printable_key(key) : parent + "." + printable_key(key);
}

std::string element_path(const std::string& parent, std::size_t index) {
  return fmt::format("{}[{}]", parent, index);
}

std::string json_kind(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::object: return "an object";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned: return "an integer";
    case nlohmann::json::value_t::number_float: return "a number";
    default: return "not a JSON value";
  }
}

double read_finite_number(const nlohmann::json& j, const std::string& path) {
  if (!j.is_number()) throw InputError(fmt::format("{}: must be a number, not {}", path, json_kind(j)));
  const double value = j.get<double>();
  if (!std::isfinite(value)) throw InputError(fmt::format("{}: must be finite (got {})", path, value));
  return value;
}

std::array<double, 3> read_number_triple(const nlohmann::json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 3)
    throw InputError(fmt::format("{}: must be an array of 3 numbers, not {}{}", path, json_kind(j),
                                 j.is_array() ? fmt::format(" of {}", j.size()) : std::string()));
  std::array<double, 3> out{};
  for (std::size_t k = 0; k < 3; ++k) out[k] = read_finite_number(j[k], element_path(path, k));
  return out;
}

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t k = 0; k <= b.size(); ++k) row[k] = k;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t k = 1; k <= b.size(); ++k) {
      const std::size_t above = row[k];
      row[k] = std::min({row[k] + 1, row[k - 1] + 1, diagonal + (a[i - 1] == b[k - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}
}  // namespace

JsonObjectReader::JsonObjectReader(const nlohmann::json& j, std::string path,
                                   std::initializer_list<const char*> fields)
    : json_(j), path_(std::move(path)), fields_(fields.begin(), fields.end()) {
  if (!j.is_object())
    throw InputError(fmt::format("{}: must be an object, not {}", path_.empty() ? "(top level)" : path_,
                                 json_kind(j)));
  for (const auto& item : json_.items()) {
    if (std::find(fields_.begin(), fields_.end(), item.key()) != fields_.end()) continue;
    std::string best;
    std::size_t best_distance = 3;  // only suggest near misses
    for (const auto& candidate : fields_) {
      // The distance is at least the length difference: skip the quadratic
      // work for a key far longer than any field (a megabyte key).
      const std::size_t longer = std::max(item.key().size(), candidate.size());
      const std::size_t shorter = std::min(item.key().size(), candidate.size());
      if (longer - shorter >= best_distance) continue;
      const std::size_t d = edit_distance(item.key(), candidate);
      if (d < best_distance) best_distance = d, best = candidate;
    }
    throw InputError(path_of(item.key()) + ": unknown field" +
                     (best.empty() ? std::string() : " (did you mean \"" + best + "\"?)"));
  }
}

const nlohmann::json& JsonObjectReader::member(const std::string& key) {
  if (std::find(fields_.begin(), fields_.end(), key) == fields_.end())
    throw std::logic_error("JsonObjectReader: field \"" + key + "\" not listed for " + path_);
  const auto it = json_.find(key);
  if (it == json_.end()) throw InputError(path_of(key) + ": missing (required field)");
  return *it;
}

bool JsonObjectReader::has(const std::string& key) const {
  return json_.contains(key);
}

double JsonObjectReader::number(const std::string& key) {
  return read_finite_number(member(key), path_of(key));
}

int JsonObjectReader::integer(const std::string& key) {
  const nlohmann::json& j = member(key);
  if (!j.is_number_integer())
    throw InputError(fmt::format("{}: must be an integer, not {}", path_of(key), json_kind(j)));
  // Unsigned values above INT64_MAX read as negative int64; compare as such.
  if (j.is_number_unsigned() ? j.get<std::uint64_t>() > static_cast<std::uint64_t>(INT_MAX)
                             : (j.get<std::int64_t>() > INT_MAX || j.get<std::int64_t>() < INT_MIN))
    throw InputError(fmt::format("{}: integer out of range ({})", path_of(key), j.dump()));
  return j.get<int>();
}

std::string JsonObjectReader::string(const std::string& key) {
  const nlohmann::json& j = member(key);
  if (!j.is_string()) throw InputError(fmt::format("{}: must be a string, not {}", path_of(key), json_kind(j)));
  return j.get<std::string>();
}

std::array<double, 3> JsonObjectReader::number_triple(const std::string& key) {
  return read_number_triple(member(key), path_of(key));
}

const nlohmann::json& JsonObjectReader::object(const std::string& key) {
  const nlohmann::json& j = member(key);
  if (!j.is_object()) throw InputError(fmt::format("{}: must be an object, not {}", path_of(key), json_kind(j)));
  return j;
}

const nlohmann::json& JsonObjectReader::array(const std::string& key) {
  const nlohmann::json& j = member(key);
  if (!j.is_array()) throw InputError(fmt::format("{}: must be an array, not {}", path_of(key), json_kind(j)));
  return j;
}

}  // namespace trajgen
