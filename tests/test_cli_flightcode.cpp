// The emitted solver and the runtime as flight code: strict C99 with gcc and
// clang, cppcheck, and a run under AddressSanitizer + UBSan; for a geometric
// spec and for the optimal-control one (runtime/ocp/ with generated/ocp_n30).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "test_cli_support.hpp"

namespace fs = std::filesystem;

namespace {

std::string source(const std::string& rel) { return std::string(TRAJGEN_SOURCE_DIR) + "/" + rel; }

using cli_test::Run;
using cli_test::sh;

bool have(const std::string& tool) { return sh("command -v " + tool + " >/dev/null").exit_code == 0; }

std::string c_sources(const std::string& spec) {
  std::string s;
  for (const auto* dir : {"runtime"}) {
    for (const auto& e : fs::directory_iterator(source(dir)))
      if (e.path().extension() == ".c") s += " " + e.path().string();
  }
  for (const auto& e : fs::directory_iterator(source("generated/" + spec)))
    if (e.path().extension() == ".c") s += " " + e.path().string();
  return s;
}

// What `trajgen solve` compiles for an ocp_lgl spec (host/runtime_library.cpp):
// the folder, runtime/ocp/, and the runtime sources that include no
// geometric spec header.
std::string ocp_sources() {
  std::string s;
  for (const auto& e : fs::directory_iterator(source("runtime"))) {
    if (e.path().extension() != ".c") continue;
    const std::string text = cli_test::slurp(e.path());
    bool spec_dependent = false;
    for (const char* h : {"#include \"tg_names.h\"", "#include \"tg_layout.h\"", "#include \"tg_qp.h\""})
      spec_dependent = spec_dependent || text.find(h) != std::string::npos;
    if (!spec_dependent) s += " " + e.path().string();
  }
  for (const auto* dir : {"runtime/ocp", "generated/ocp_n30"})
    for (const auto& e : fs::directory_iterator(source(dir)))
      if (e.path().extension() == ".c") s += " " + e.path().string();
  return s;
}
std::string ocp_includes() {
  return " -I" + source("runtime") + " -I" + source("runtime/ocp") + " -I" + source("generated/ocp_n30") + " ";
}

const char* kStrict = " -std=c99 -Wall -Wextra -Wpedantic -Werror ";

// Builds driver (a path below the sources) with the sources and include
// flags given under AddressSanitizer + UBSan (any finding aborts) in a
// scratch folder named folder, and runs it.
Run run_sanitized(const std::string& folder, const std::string& includes_and_sources, const std::string& driver) {
  const fs::path out = fs::temp_directory_path() / folder;
  fs::create_directories(out);
  const std::string exe = (out / "driver").string();
  const Run build = sh(std::string("cc") + kStrict + "-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all " +
                       includes_and_sources + " " + source(driver) + " -lm -o " + exe);
  INFO(build.output);
  REQUIRE(build.exit_code == 0);
  return sh(exe);
}

}  // namespace

TEST_CASE("runtime and generated code compile strictly with gcc and clang") {
  for (const std::string cc : {"gcc", "clang"}) {
    if (!have(cc)) {
      WARN(cc << " not installed: skipped");
      continue;
    }
    for (const std::string spec : {"ascent_n5", "ascent_n30"}) {
      const fs::path out = fs::temp_directory_path() / ("tg_strict_" + cc + "_" + spec);
      fs::create_directories(out);
      const Run r = sh("cd " + out.string() + " && " + cc + kStrict + "-O2 -c -I" + source("runtime") +
                       " -I" + source("generated/" + spec) + c_sources(spec));
      INFO(cc << " " << spec << "\n" << r.output);
      CHECK(r.exit_code == 0);
    }
  }
}

TEST_CASE("the OCP's runtime and generated folder compile strictly with gcc and clang", "[flight][ocp]") {
  const std::string sources = ocp_sources();
  REQUIRE(sources.find("tg_ocp_solve.c") != std::string::npos);
  REQUIRE(sources.find("tg_scp.c") == std::string::npos);  // the geometric loop needs a geometric folder
  for (const std::string cc : {"gcc", "clang"}) {
    if (!have(cc)) {
      WARN(cc << " not installed: skipped");
      continue;
    }
    const fs::path out = fs::temp_directory_path() / ("tg_strict_ocp_" + cc);
    fs::create_directories(out);
    const Run r = sh("cd " + out.string() + " && " + cc + kStrict + "-O2 -c" + ocp_includes() + sources);
    INFO(cc << "\n" << r.output);
    CHECK(r.exit_code == 0);
  }
}

TEST_CASE("runtime and generated code build under the compilers' usual -std modes", "[flight]") {
  // glibc and newlib declare finite() under gnu modes / _DEFAULT_SOURCE: a
  // runtime helper of that name broke every build but -std=c99.
  for (const std::string cc : {"gcc", "clang"}) {
    if (!have(cc)) continue;
    for (const std::string std : {"c99", "gnu99", "c11", "gnu17"}) {
      for (const std::string extra : {"", "-D_DEFAULT_SOURCE"}) {
        const fs::path out = fs::temp_directory_path() / ("tg_std_" + cc + "_" + std);
        fs::create_directories(out);
        const Run r = sh("cd " + out.string() + " && " + cc + " -std=" + std + " " + extra +
                         " -Wall -Wextra -Werror -O1 -c -I" + source("runtime") + " -I" +
                         source("generated/ascent_n10") + c_sources("ascent_n10"));
        INFO(cc << " -std=" << std << " " << extra << "\n" << r.output);
        CHECK(r.exit_code == 0);
      }
    }
  }
}

TEST_CASE("the runtime refuses to compile under -ffast-math or -ffinite-math-only", "[flight]") {
  // Those flags let the compiler delete NaN tests: the feasible gate would
  // then pass a NaN. Every runtime source must stop the build with the reason.
  for (const std::string flag : {"-ffast-math", "-ffinite-math-only"}) {
    for (const std::string dir : {"runtime", "runtime/ocp"}) {
      const std::string inc = dir == "runtime" ? " -I" + source("runtime") + " -I" + source("generated/ascent_n10") + " "
                                               : ocp_includes();
      for (const auto& e : fs::directory_iterator(source(dir))) {
        if (e.path().extension() != ".c") continue;
        const fs::path out = fs::temp_directory_path() / "tg_fastmath.o";
        const Run r = sh(std::string("cc -std=c99 ") + flag + " -c" + inc + e.path().string() + " -o " + out.string());
        INFO(flag << " " << e.path().string() << "\n" << r.output);
        CHECK(r.exit_code != 0);
        CHECK(r.output.find("fast-math") != std::string::npos);
      }
    }
  }
}

TEST_CASE("cppcheck finds nothing in the runtime and the generated code") {
  if (!have("cppcheck")) {
    WARN("cppcheck not installed: skipped");
    return;
  }
  const Run r = sh("cppcheck --quiet --error-exitcode=1 --std=c99 --enable=warning,portability,performance "
                   "--suppress=missingIncludeSystem -I" + source("runtime") + " -I" +
                   source("generated/ascent_n30") + c_sources("ascent_n30"));
  INFO(r.output);
  CHECK(r.exit_code == 0);
}

TEST_CASE("cppcheck finds nothing in the OCP's runtime and generated folder", "[ocp]") {
  if (!have("cppcheck")) {
    WARN("cppcheck not installed: skipped");
    return;
  }
  const Run r = sh("cppcheck --quiet --error-exitcode=1 --std=c99 --enable=warning,portability,performance "
                   "--suppress=missingIncludeSystem" + ocp_includes() + ocp_sources());
  INFO(r.output);
  CHECK(r.exit_code == 0);
}

TEST_CASE("an OCP solve, cold and warm, under AddressSanitizer and UBSan is clean and feasible", "[ocp]") {
  const Run r = run_sanitized("tg_sanitize_ocp", ocp_includes() + ocp_sources(), "tests/flight/ocp_sanitize_driver.c");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(r.output.rfind("feasible", 0) == 0);
  CHECK(r.output.find("\nfeasible") != std::string::npos);
}

TEST_CASE("a solve under AddressSanitizer and UBSan is clean and feasible") {
  const Run r = run_sanitized("tg_sanitize",
                              " -I" + source("runtime") + " -I" + source("generated/ascent_n30") + c_sources("ascent_n30"),
                              "tests/flight/sanitize_driver.c");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(r.output.rfind("feasible", 0) == 0);
}
