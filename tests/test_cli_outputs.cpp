// What trajgen's outputs may replace (issue 7, item 5): only regular files
// and new names, never a symbolic link, device or FIFO; an existing file
// keeps its mode; output folders hold exactly this run's files; and when one
// output of a command cannot be written, none of them is.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/types.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_cli_support.hpp"

namespace fs = std::filesystem;

namespace {

using cli_test::Run;
Run run(const std::string& arguments) { return cli_test::trajgen(arguments); }

const std::string kSpec = std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json";
const std::string kScenario = std::string(TRAJGEN_SOURCE_DIR) + "/problems/scenarios/example.json";

std::string solve(const std::string& options) { return "solve " + kSpec + " " + kScenario + " " + options; }

fs::path scratch(const std::string& name) { return cli_test::scratch_dir("cli_outputs", name); }

using cli_test::slurp;
using cli_test::spit;

// Names in dir (not recursive), sorted, so leftovers show in a failure.
std::string listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string out;
  for (const auto& n : names) out += n + " ";
  return out;
}

struct stat lstat_of(const fs::path& p) {
  struct stat info {};
  REQUIRE(::lstat(p.c_str(), &info) == 0);
  return info;
}

// A trajectory for check to verify.
fs::path solved_trajectory(const fs::path& dir) {
  const fs::path t = dir / "solved.json";
  REQUIRE(run(solve("-o " + t.string())).exit_code == 0);
  return t;
}

}  // namespace

TEST_CASE("a symbolic link as an output is refused, and the file it points to is untouched") {
  const fs::path dir = scratch("symlink");
  const fs::path trajectory = solved_trajectory(dir);
  spit(dir / "real.txt", "keep\n");
  fs::create_symlink(dir / "real.txt", dir / "link.json");
  fs::create_symlink(dir / "real.txt", dir / "link.svg");
  const Run solved = run(solve("-o " + (dir / "link.json").string()));
  CHECK(solved.exit_code == 2);
  CHECK(solved.output.find((dir / "link.json").string() + ": cannot write (it is a symbolic link") !=
        std::string::npos);
  const Run checked = run("check " + kSpec + " " + kScenario + " " + trajectory.string() + " --plot " +
                          (dir / "link.svg").string());
  CHECK(checked.exit_code == 2);
  CHECK(checked.output.find("symbolic link") != std::string::npos);
  CHECK(fs::is_symlink(dir / "link.json"));
  CHECK(fs::is_symlink(dir / "link.svg"));
  CHECK(slurp(dir / "real.txt") == "keep\n");
  CHECK(listing(dir) == "link.json link.svg real.txt solved.json ");
  fs::remove_all(dir);
}

TEST_CASE("a FIFO as an output is refused without blocking") {
  const fs::path dir = scratch("fifo");
  const fs::path trajectory = solved_trajectory(dir);
  const fs::path fifo = dir / "pipe.svg";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // timeout: opening a FIFO for writing blocks until a reader comes (exit 124).
  const Run checked = cli_test::sh("timeout 20 " + std::string(TRAJGEN_BINARY) + " check " + kSpec + " " +
                                   kScenario + " " + trajectory.string() + " --plot " + fifo.string());
  CHECK(checked.exit_code == 2);
  CHECK(checked.output.find("it is a FIFO") != std::string::npos);
  const Run solved = cli_test::sh("timeout 20 " + std::string(TRAJGEN_BINARY) + " " + solve("-o " + fifo.string()));
  CHECK(solved.exit_code == 2);
  CHECK(S_ISFIFO(lstat_of(fifo).st_mode));
  fs::remove_all(dir);
}

TEST_CASE("a device as an output is refused and stays a device") {
  const fs::path dir = scratch("device");
  // A null device of our own (root only): the old code replaced the target
  // by a regular file, which must not happen to the system's /dev/null.
  // Without root, /dev/null itself: /dev cannot be written to anyway.
  const fs::path own = dir / "null";
  const fs::path device = ::mknod(own.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0 ? own : fs::path("/dev/null");
  const Run solved = run(solve("-o " + device.string()));
  CHECK(solved.exit_code == 2);
  CHECK(solved.output.find("it is a character device") != std::string::npos);
  CHECK(S_ISCHR(lstat_of(device).st_mode));
  const Run bench = run("bench " + kSpec + " --count 1 --json " + device.string());
  CHECK(bench.exit_code == 2);
  CHECK(S_ISCHR(lstat_of(device).st_mode));
  CHECK(S_ISCHR(lstat_of("/dev/null").st_mode));
  fs::remove_all(dir);
}

TEST_CASE("a replaced file keeps its mode") {
  const fs::path dir = scratch("mode");
  spit(dir / "t.json", "old\n");
  spit(dir / "t.svg", "old\n");
  fs::permissions(dir / "t.json", fs::perms(0604));
  fs::permissions(dir / "t.svg", fs::perms(0640));
  const Run r = run(solve("-o " + (dir / "t.json").string() + " --plot " + (dir / "t.svg").string()));
  CHECK(r.exit_code == 0);
  CHECK(slurp(dir / "t.json") != "old\n");
  CHECK(slurp(dir / "t.svg") != "old\n");
  CHECK((lstat_of(dir / "t.json").st_mode & 07777) == 0604);
  CHECK((lstat_of(dir / "t.svg").st_mode & 07777) == 0640);
  CHECK(listing(dir) == "t.json t.svg ");
  fs::remove_all(dir);
}

TEST_CASE("--dump-qp holds exactly this solve's subproblems, and refuses a folder with other files") {
  const fs::path dir = scratch("dump");
  const fs::path qps = dir / "qps";
  fs::create_directories(qps);
  spit(qps / "qp_999.json", "{}\n");  // a stale dump of a longer solve
  const Run r = run(solve("--dump-qp " + qps.string()));
  CHECK(r.exit_code == 0);
  CHECK_FALSE(fs::exists(qps / "qp_999.json"));
  CHECK(fs::exists(qps / "qp_001.json"));
  CHECK(listing(dir) == "qps ");
  // Anything but a dump is refused, not deleted; nothing else is written.
  spit(qps / "notes.txt", "mine\n");
  const Run refused = run(solve("-o " + (dir / "t.json").string() + " --dump-qp " + qps.string()));
  CHECK(refused.exit_code == 2);
  CHECK(refused.output.find("it holds notes.txt") != std::string::npos);
  CHECK(slurp(qps / "notes.txt") == "mine\n");
  CHECK(fs::exists(qps / "qp_001.json"));
  CHECK(listing(dir) == "qps ");
  fs::remove_all(dir);
}

TEST_CASE("generate -o refuses a folder holding files it does not write, or a link") {
  const fs::path dir = scratch("generate");
  fs::create_directories(dir / "src");
  spit(dir / "src" / "main.c", "int main(void) { return 0; }\n");
  const Run r = run("generate " + kSpec + " -o " + (dir / "src").string());
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("it holds main.c") != std::string::npos);
  CHECK(slurp(dir / "src" / "main.c") == "int main(void) { return 0; }\n");
  // Its own earlier output is replaced.
  CHECK(run("generate " + kSpec + " -o " + (dir / "out").string()).exit_code == 0);
  CHECK(run("generate " + kSpec + " -o " + (dir / "out").string()).exit_code == 0);
  fs::create_directory_symlink(dir / "src", dir / "link");
  CHECK(run("generate " + kSpec + " -o " + (dir / "link").string()).exit_code == 2);
  CHECK(fs::is_symlink(dir / "link"));
  CHECK(listing(dir) == "link out src ");
  CHECK(listing(dir / "src") == "main.c ");
  fs::remove_all(dir);
}

TEST_CASE("when one output cannot be written, none of the command's outputs is left") {
  const fs::path dir = scratch("together");
  const std::string trajectory = (dir / "t.json").string();
  // The plot's folder does not exist.
  const Run missing = run(solve("-o " + trajectory + " --plot " + (dir / "none" / "t.svg").string()));
  CHECK(missing.exit_code == 2);
  CHECK(missing.output.find("does not exist") != std::string::npos);
  // The plot is a directory.
  fs::create_directories(dir / "plot.svg");
  const Run directory = run(solve("-o " + trajectory + " --plot " + (dir / "plot.svg").string() + " --dump-qp " +
                                  (dir / "qps").string()));
  CHECK(directory.exit_code == 2);
  // One name for two outputs.
  const Run twice = run(solve("-o " + trajectory + " --plot " + trajectory));
  CHECK(twice.exit_code == 2);
  CHECK(twice.output.find("given for two outputs") != std::string::npos);
  CHECK(listing(dir) == "plot.svg ");
  fs::remove_all(dir);
}
