// The placeholder mechanism of templates/: "{{NAME}}" is replaced by the
// value of NAME. Every placeholder must have a value (a typo is an error).
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace trajgen {

using TemplateValues = std::map<std::string, std::string>;

std::string fill_template(const std::string& text, const TemplateValues& values,
                          const std::string& template_name);
// templates/<name> as embedded in the tool (qp/embedded_files.hpp), or read
// from $TRAJGEN_TEMPLATE_DIR when that is set.
std::string read_template(const std::string& name);

// C initialiser "{ 1, 2, ... }" wrapped at about 100 columns; "{ 0 }" when empty.
std::string c_int_array(const std::vector<int>& values);
// Shortest round-trip literal of a double, valid C (e.g. "1e-09", "0.5", "-3.0").
std::string c_double(double value);

}  // namespace trajgen
