// Running shell commands from the CLI tests: exit code and combined output.
#pragma once
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace cli_test {

struct Run {
  int exit_code;
  std::string output;  // stdout and stderr together
};

inline Run sh(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  char buf[4096];
  size_t got;
  while ((got = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, got);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// A fresh folder <tmp>/trajgen_<prefix>_<pid>_<name>: per process, so that
// test runs of several checkouts on one machine do not meet.
inline std::filesystem::path scratch_dir(const std::string& prefix, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() /
                       ("trajgen_" + prefix + "_" + std::to_string(::getpid()) + "_" + name);
  std::error_code ec;
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ec);  // a read-only leftover
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void spit(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

// The trajgen binary under test with these arguments.
inline Run trajgen(const std::string& arguments) { return sh(std::string(TRAJGEN_BINARY) + " " + arguments); }

}  // namespace cli_test
