// Helpers shared by the tests of generator/spec (test_spec_*.cpp).
#pragma once
#include <stdlib.h>  // mkdtemp (POSIX)

#include <fstream>
#include <stdexcept>
#include <functional>
#include <sstream>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "spec/scenario.hpp"
#include "spec/spec.hpp"

namespace spec_test {

inline std::string source_path(const std::string& relative) { return std::string(TRAJGEN_SOURCE_DIR) + "/" + relative; }

inline nlohmann::json read_json(const std::string& relative) {
  std::ifstream in(source_path(relative));
  return nlohmann::json::parse(in);
}

inline nlohmann::json paper_spec_json() { return read_json("problems/ascent_n30.json"); }
inline trajgen::Spec paper_spec() { return trajgen::parse_spec(paper_spec_json()); }

// The message of the InputError that f throws, or "" if it throws none.
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const trajgen::InputError& e) {
    return e.what();
  }
  return "";
}
inline std::string spec_error(const nlohmann::json& j) {
  return error_of([&] { trajgen::parse_spec(j); });
}
inline std::string scenario_error(const nlohmann::json& j, const trajgen::Spec* spec = nullptr) {
  return error_of([&] { trajgen::parse_scenario(j, spec); });
}

// "/vehicle/mass" -> "vehicle.mass", "/obstacles/2/center/1" -> "obstacles[2].center[1]".
inline std::string dotted(const nlohmann::json::json_pointer& pointer) {
  std::string out;
  std::istringstream parts(pointer.to_string());
  std::string part;
  std::getline(parts, part, '/');  // empty piece before the first '/'
  while (std::getline(parts, part, '/')) {
    const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
    out += index ? "[" + part + "]" : (out.empty() ? "" : ".") + part;
  }
  return out;
}

// Pointers to every leaf (non-container value) and every object of j.
inline void walk(const nlohmann::json& j, const nlohmann::json::json_pointer& at,
                 std::vector<nlohmann::json::json_pointer>& leaves, std::vector<nlohmann::json::json_pointer>& objects) {
  if (j.is_object()) {
    objects.push_back(at);
    for (const auto& item : j.items()) walk(item.value(), at / item.key(), leaves, objects);
  } else if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k) walk(j[k], at / k, leaves, objects);
  } else {
    leaves.push_back(at);
  }
}
inline std::vector<nlohmann::json::json_pointer> leaves_of(const nlohmann::json& j) {
  std::vector<nlohmann::json::json_pointer> leaves, objects;
  walk(j, nlohmann::json::json_pointer(), leaves, objects);
  return leaves;
}
inline std::vector<nlohmann::json::json_pointer> objects_of(const nlohmann::json& j) {
  std::vector<nlohmann::json::json_pointer> leaves, objects;
  walk(j, nlohmann::json::json_pointer(), leaves, objects);
  return objects;
}

// A fresh empty directory under /tmp (mkdtemp), for file tests.
inline std::string fresh_directory() {
  char name[] = "/tmp/trajgen_spec_test_XXXXXX";
  const char* made = mkdtemp(name);
  if (!made) throw std::runtime_error("mkdtemp failed");
  return made;
}

inline bool starts_with(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace spec_test
