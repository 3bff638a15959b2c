#include "qp/template_fill.hpp"

#include "qp/embedded_files.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <fmt/format.h>

namespace trajgen {

std::string fill_template(const std::string& text, const TemplateValues& values,
                          const std::string& template_name) {
  std::string out;
  out.reserve(text.size() * 2);
  size_t pos = 0;
  while (true) {
    size_t open = text.find("{{", pos);
    if (open == std::string::npos) break;
    size_t close = text.find("}}", open + 2);
    if (close == std::string::npos)
      throw std::logic_error(fmt::format("{}: unterminated placeholder", template_name));
    std::string key = text.substr(open + 2, close - open - 2);
    auto it = values.find(key);
    if (it == values.end())
      throw std::logic_error(fmt::format("{}: no value for placeholder {{{{{}}}}}", template_name, key));
    out.append(text, pos, open - pos);
    out += it->second;
    pos = close + 2;
  }
  out.append(text, pos, std::string::npos);
  return out;
}

std::string read_template(const std::string& name) {
  const char* env = std::getenv("TRAJGEN_TEMPLATE_DIR");
  if (!(env && *env)) {  // the templates the tool was built with
    const EmbeddedFile* f = find_embedded("templates/" + name);
    if (!f) throw std::runtime_error(fmt::format("template {}: not embedded in this trajgen", name));
    return embedded_text(*f);
  }
  const std::filesystem::path dir(env);
  std::ifstream in(dir / name, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("template {}: cannot read it", (dir / name).string()));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace trajgen
