#include "qp/emitted_file.hpp"

#include <fstream>
#include <stdexcept>

namespace trajgen {

void write_emitted_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
  out << text;
  if (!out.flush()) throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace trajgen
