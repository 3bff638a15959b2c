#include "cli/output_directory.hpp"

#include <unistd.h>

#include <string>

namespace trajgen {

namespace fs = std::filesystem;

void write_directory_atomically(const fs::path& target,
                                const std::function<void(const fs::path&)>& fill) {
  const fs::path absolute = fs::absolute(target);
  const std::string tag = std::to_string(::getpid());
  const fs::path staging = absolute.parent_path() / (absolute.filename().string() + ".partial-" + tag);
  const fs::path previous = absolute.parent_path() / (absolute.filename().string() + ".old-" + tag);
  fs::remove_all(staging);
  fs::create_directories(staging);
  try {
    fill(staging);
  } catch (...) {
    fs::remove_all(staging);
    throw;
  }
  if (fs::exists(absolute)) fs::rename(absolute, previous);
  fs::rename(staging, absolute);
  fs::remove_all(previous);
}

}  // namespace trajgen
