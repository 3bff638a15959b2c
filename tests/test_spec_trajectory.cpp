// Trajectory I/O (formats.md, "Trajectory") and atomic writing: a failed
// write throws and leaves nothing behind, and never a half-written file.
#include <catch2/catch.hpp>
#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "spec/trajectory.hpp"
#include "test_spec_helpers.hpp"

using nlohmann::json;
using spec_test::error_of;
using spec_test::starts_with;

namespace {

trajgen::Trajectory sample() {
  trajgen::Trajectory t;
  t.status = "feasible";
  t.iterations = 3;
  t.solve_time_s = 0.00042;
  t.cost = 123.4;
  for (int i = 0; i < 4; ++i) {
    trajgen::TrajectoryPoint p;
    p.t = 0.1 * i, p.x = 33.3 * i, p.y = 0.1 / 3 * i, p.z = 10, p.v = 8 + i;
    p.gamma = 1e-300 * i, p.psi = -0.25 * i, p.a = 0.1, p.omega_gamma = -1e-17, p.omega_psi = 0.3;
    p.thrust = 0.3, p.bank = 0.01 * i, p.alpha = 0.05;
    t.points.push_back(p);
  }
  t.extra = {{"scenario", "example.json"}, {"max_violation", 1e-9}};
  return t;
}

std::vector<std::string> files_in(const std::string& directory) {
  std::vector<std::string> names;
  if (DIR* d = opendir(directory.c_str())) {
    while (const dirent* entry = readdir(d))
      if (std::string(entry->d_name) != "." && std::string(entry->d_name) != "..") names.push_back(entry->d_name);
    closedir(d);
  }
  return names;
}

std::string contents(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("trajectory round trip keeps every bit and the extra fields", "[trajectory]") {
  const trajgen::Trajectory t = sample();
  const json j = trajgen::trajectory_to_json(t);
  for (const char* field : {"status", "iterations", "solve_time_s", "cost", "points", "scenario", "max_violation"})
    CHECK(j.contains(field));
  CHECK(j["points"][0].size() == 13);
  // Through text, as a file would go.
  const trajgen::Trajectory back = trajgen::parse_trajectory(json::parse(j.dump()));
  CHECK(back.status == t.status);
  CHECK(back.iterations == t.iterations);
  CHECK(back.solve_time_s == t.solve_time_s);
  CHECK(back.cost == t.cost);
  REQUIRE(back.points.size() == t.points.size());
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    const auto& a = t.points[i];
    const auto& b = back.points[i];
    CHECK(std::vector<double>{a.t, a.x, a.y, a.z, a.v, a.gamma, a.psi, a.a, a.omega_gamma, a.omega_psi, a.thrust,
                              a.bank, a.alpha} ==
          std::vector<double>{b.t, b.x, b.y, b.z, b.v, b.gamma, b.psi, b.a, b.omega_gamma, b.omega_psi, b.thrust,
                              b.bank, b.alpha});
  }
  CHECK(back.extra == t.extra);
  CHECK(trajgen::trajectory_to_json(back) == j);
}

TEST_CASE("extra fields never override the required ones", "[trajectory]") {
  trajgen::Trajectory t = sample();
  t.extra["status"] = "something else";
  CHECK(trajgen::trajectory_to_json(t)["status"] == "feasible");
}

TEST_CASE("trajectory reader: unknown fields ignored, required ones named", "[trajectory]") {
  json j = trajgen::trajectory_to_json(sample());
  j["points"][1]["curvature"] = 0.5;  // unknown point fields are ignored
  CHECK_NOTHROW(trajgen::parse_trajectory(j));
  for (const char* field : {"status", "iterations", "solve_time_s", "cost", "points"}) {
    json bad = j;
    bad.erase(field);
    CHECK(error_of([&] { trajgen::parse_trajectory(bad); }) == std::string(field) + ": missing (required field)");
  }
  json bad = j;
  bad["points"][2].erase("omega_psi");
  CHECK(error_of([&] { trajgen::parse_trajectory(bad); }) == "points[2].omega_psi: missing (required field)");
  bad = j;
  bad["points"][2]["x"] = "12";
  CHECK(starts_with(error_of([&] { trajgen::parse_trajectory(bad); }), "points[2].x: must be a number"));
  bad = j;
  bad["iterations"] = -1;
  CHECK(starts_with(error_of([&] { trajgen::parse_trajectory(bad); }), "iterations: must be a non-negative integer"));
  bad = j;
  bad["status"] = 1;
  CHECK(starts_with(error_of([&] { trajgen::parse_trajectory(bad); }), "status: must be a string"));
}

TEST_CASE("non-finite numbers are written as null and read back as NaN", "[trajectory]") {
  trajgen::Trajectory t = sample();
  t.cost = std::numeric_limits<double>::infinity();
  t.points[1].x = std::nan("");
  const json j = json::parse(trajgen::trajectory_to_json(t).dump());
  CHECK(j["cost"].is_null());
  const trajgen::Trajectory back = trajgen::parse_trajectory(j);
  CHECK(std::isnan(back.cost));
  CHECK(std::isnan(back.points[1].x));
  CHECK(back.points[1].y == t.points[1].y);
}

TEST_CASE("write_json_atomically writes, replaces, and load_trajectory reads it", "[trajectory]") {
  const std::string directory = spec_test::fresh_directory();
  const std::string path = directory + "/trajectory.json";
  trajgen::write_json_atomically(path, trajgen::trajectory_to_json(sample()));
  CHECK(trajgen::load_trajectory(path).points.size() == 4);
  trajgen::Trajectory second = sample();
  second.status = "infeasible";
  trajgen::write_json_atomically(path, trajgen::trajectory_to_json(second));
  CHECK(trajgen::load_trajectory(path).status == "infeasible");
  CHECK(files_in(directory) == std::vector<std::string>{"trajectory.json"});  // no temporary left
  CHECK(contents(path).back() == '\n');
  std::remove(path.c_str());
  rmdir(directory.c_str());
}

TEST_CASE("a failed write throws and leaves nothing behind", "[trajectory]") {
  const std::string directory = spec_test::fresh_directory();
  // Into a directory that does not exist.
  const std::string missing = directory + "/no_such_dir/trajectory.json";
  const std::string message = error_of([&] { trajgen::write_json_atomically(missing, json{{"a", 1}}); });
  CHECK(starts_with(message, missing + ": cannot write"));
  CHECK(files_in(directory).empty());
  // Onto a path that is a directory: the rename fails after the data was
  // written; the temporary must be gone and the directory untouched.
  const std::string blocker = directory + "/out.json";
  REQUIRE(mkdir(blocker.c_str(), 0700) == 0);
  CHECK(starts_with(error_of([&] { trajgen::write_json_atomically(blocker, json{{"a", 1}}); }), blocker + ": cannot write"));
  CHECK(files_in(directory) == std::vector<std::string>{"out.json"});
  rmdir(blocker.c_str());
  // A value that cannot be serialised (invalid UTF-8) fails before any file
  // exists, so the old file stays whole.
  const std::string path = directory + "/keep.json";
  trajgen::write_json_atomically(path, json{{"a", 1}});
  const std::string before = contents(path);
  CHECK(starts_with(error_of([&] { trajgen::write_json_atomically(path, json{{"a", "\xff\xfe"}}); }), path + ": cannot write"));
  CHECK(contents(path) == before);
  CHECK(files_in(directory) == std::vector<std::string>{"keep.json"});
  // Unreadable trajectory files are named.
  CHECK(error_of([&] { trajgen::load_trajectory(directory + "/none.json"); }) == directory + "/none.json: cannot open file");
  std::remove(path.c_str());
  rmdir(directory.c_str());
}
