// The placeholder mechanism of templates/: "{{NAME}}" is replaced by the
// value of NAME. Every placeholder must have a value (a typo is an error).
#pragma once
#include <filesystem>
#include <map>
#include <string>

namespace trajgen {

using TemplateValues = std::map<std::string, std::string>;

std::string fill_template(const std::string& text, const TemplateValues& values,
                          const std::string& template_name);
// templates/<name> as embedded in the tool (qp/embedded_files.hpp), or read
// from $TRAJGEN_TEMPLATE_DIR when that is set.
std::string read_template(const std::string& name);

}  // namespace trajgen
