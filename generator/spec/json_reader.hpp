// Strict reading of one JSON object whose fields are all listed up front:
// a field not in the list is refused at once, with the nearest listed name
// as a hint (a typo must not be silently ignored, nor reported as a
// confusing "missing"); every field read must be there with the right type
// and a finite value. Errors are InputError "<path>: <reason>" with the JSON
// path of the field.
#pragma once
#include <array>
#include <initializer_list>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "spec/spec.hpp"

namespace trajgen {

// A key as shown in messages: control characters and backslashes escaped
// (\n, \u0000, \\), cut after 60 characters with "…(N bytes)" appended, so a
// hostile key cannot break or flood the one-line message.
std::string printable_key(const std::string& key);
// "a.b" from "a" and "b" (b printable); just "b" at the root (empty parent).
std::string field_path(const std::string& parent, const std::string& key);
// "a[3]".
std::string element_path(const std::string& parent, std::size_t index);
// The JSON type of j in words ("a string", "an array", ...), for messages.
std::string json_kind(const nlohmann::json& j);

// A finite JSON number (integer or floating); NaN/Inf are refused even when
// a json value was built in C++ rather than parsed.
double read_finite_number(const nlohmann::json& j, const std::string& path);
// A JSON array of exactly three finite numbers.
std::array<double, 3> read_number_triple(const nlohmann::json& j, const std::string& path);

class JsonObjectReader {
 public:
  // Throws unless j is a JSON object whose keys are all among fields.
  JsonObjectReader(const nlohmann::json& j, std::string path, std::initializer_list<const char*> fields);

  double number(const std::string& key);
  // A JSON integer (not 30.0) that fits an int.
  int integer(const std::string& key);
  std::string string(const std::string& key);
  std::array<double, 3> number_triple(const std::string& key);
  // The raw member, after checking it is an object / array.
  const nlohmann::json& object(const std::string& key);
  const nlohmann::json& array(const std::string& key);
  // Whether an optional member is present.
  bool has(const std::string& key) const;

  std::string path_of(const std::string& key) const { return field_path(path_, key); }

 private:
  const nlohmann::json& member(const std::string& key);
  const nlohmann::json& json_;
  std::string path_;
  std::vector<std::string> fields_;
};

}  // namespace trajgen
