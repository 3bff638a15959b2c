// write_json_atomically: the file at path is either the old one or the
// complete new one, never a half-written mix (a reader such as a ground
// station may poll it).
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <fmt/format.h>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

#include "spec/trajectory.hpp"
#include "spec/spec.hpp"

namespace trajgen {
namespace {

// Unique within this process and, with the pid, across processes.
std::string temporary_path_beside(const std::string& path) {
  static std::atomic<unsigned> counter{0};
#if defined(__unix__) || defined(__APPLE__)
  const long pid = static_cast<long>(getpid());
#else
  const long pid = 0;
#endif
  return fmt::format("{}.tmp.{}.{}", path, pid, counter++);
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int error_number) {
  throw InputError(fmt::format("{}: cannot write ({}: {})", path, what, std::strerror(error_number)));
}

}  // namespace

void write_json_atomically(const std::string& path, const nlohmann::json& j) {
  std::string text;
  try {
    text = j.dump(2) + "\n";
  } catch (const nlohmann::json::exception& e) {  // e.g. a string that is not UTF-8
    throw InputError(fmt::format("{}: cannot write ({})", path, e.what()));
  }
  const std::string temporary = temporary_path_beside(path);
  std::FILE* file = std::fopen(temporary.c_str(), "wbx");  // x: never reuse an existing file
  if (!file) fail(path, "create " + temporary, errno);
  bool ok = std::fwrite(text.data(), 1, text.size(), file) == text.size() && std::fflush(file) == 0;
  int error_number = errno;
#if defined(__unix__) || defined(__APPLE__)
  // Data on disk before the rename makes it visible, so a crash cannot
  // leave an empty file under the final name.
  if (ok && fsync(fileno(file)) != 0) ok = false, error_number = errno;
#endif
  if (std::fclose(file) != 0 && ok) ok = false, error_number = errno;
  if (!ok) {
    std::remove(temporary.c_str());
    fail(path, "write", error_number);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    error_number = errno;
    std::remove(temporary.c_str());
    fail(path, "rename", error_number);
  }
}

}  // namespace trajgen
