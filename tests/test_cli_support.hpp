// Running shell commands from the CLI tests: exit code and combined output.
#pragma once
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdio>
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

// The trajgen binary under test with these arguments.
inline Run trajgen(const std::string& arguments) { return sh(std::string(TRAJGEN_BINARY) + " " + arguments); }

}  // namespace cli_test
