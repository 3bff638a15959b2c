#include "qp/qp_instance_file.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <fmt/format.h>

#include "common/input_error.hpp"
#include "qp/qp_json.hpp"
#include "qp/qps_reader.hpp"

namespace trajgen {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

QpInstance read_qp_instance(const std::string& path) {
  std::string ext = lower_extension(path);
  bool json = ext == ".json";
  if (ext != ".json" && ext != ".sif" && ext != ".qps" && ext != ".mps") {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open file", path));
    char c = 0;
    while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {}
    json = c == '{';
  }
  return json ? read_qp_json_file(path) : read_qps_file(path);
}

}  // namespace trajgen
