// The runtime cache of `trajgen solve`: nobody else can plant a shared object
// in it, a damaged entry is rebuilt (never loaded), a read-only cache with a
// valid entry is used untouched, and compiler failures say why and where the
// log is. SHA-256 against the FIPS 180 test vectors.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "host/sha256.hpp"
#include "test_cli_support.hpp"

namespace fs = std::filesystem;

namespace {

using cli_test::Run;

const std::string kSpec = std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n5.json";
const std::string kScenario = std::string(TRAJGEN_SOURCE_DIR) + "/problems/scenarios/example.json";

fs::path scratch(const std::string& name) { return cli_test::scratch_dir("cli_cache_test", name); }

using cli_test::slurp;
using cli_test::spit;

mode_t mode_of(const fs::path& p) {
  struct stat st;
  REQUIRE(::lstat(p.c_str(), &st) == 0);
  return st.st_mode & 07777;
}

// `trajgen solve` with the cache in cache_dir (after env, e.g. "CC=false").
Run solve(const fs::path& cache_dir, const fs::path& out, const std::string& env = "") {
  return cli_test::sh("env TRAJGEN_CACHE_DIR=" + cache_dir.string() + " " + env + " " + TRAJGEN_BINARY +
                      " solve " + kSpec + " " + kScenario + " -o " + out.string());
}

// The one entry folder of a cache.
fs::path only_entry(const fs::path& cache) {
  fs::path found;
  int n = 0;
  for (const auto& e : fs::directory_iterator(cache))
    if (e.is_directory() && e.path().filename().string().rfind("ascent_n5-", 0) == 0) found = e.path(), ++n;
  REQUIRE(n == 1);
  return found;
}

// A cache holding one valid entry for kSpec, built once and copied per test.
fs::path valid_cache(const std::string& name) {
  static const fs::path built = [] {
    const fs::path dir = scratch("built");
    const Run r = solve(dir / "cache", dir / "t.json");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    return dir / "cache";
  }();
  const fs::path dir = scratch(name);
  fs::copy(built, dir / "cache", fs::copy_options::recursive);
  fs::permissions(dir / "cache", fs::perms::owner_all, fs::perm_options::replace);
  return dir / "cache";
}

// A shared object whose constructor leaves marker behind: what an attacker
// would plant; with_record also writes a matching hash record.
void plant(const fs::path& entry, const fs::path& marker, bool with_record = true) {
  const fs::path src = entry.parent_path().parent_path() / "plant.c";
  spit(src, "#include <stdio.h>\n__attribute__((constructor)) static void run(void) {\n"
            "  FILE* f = fopen(\"" + marker.string() + "\", \"w\"); if (f) fclose(f); }\n");
  const fs::path so = entry / "libtg_runtime.so";
  fs::remove(so);
  REQUIRE(cli_test::sh("cc -shared -fPIC -o " + so.string() + " " + src.string()).exit_code == 0);
  // Even a matching record must not make it trusted in a folder others can write.
  if (with_record) spit(entry / "libtg_runtime.so.sha256", trajgen::sha256_hex(slurp(so)) + "\n");
}

bool has(const Run& r, const std::string& text) { return r.output.find(text) != std::string::npos; }

// Everything observable about a folder tree: each path's type, size, mtime
// and bytes, and each folder's mtime (which moves when an entry is made or
// removed in it, even one removed again).
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> s;
  const auto record = [&](const fs::path& p) {
    struct stat st;
    REQUIRE(::lstat(p.c_str(), &st) == 0);
    std::string v = std::to_string(st.st_mode) + " " + std::to_string(st.st_size) + " " +
                    std::to_string(st.st_mtim.tv_sec) + "." + std::to_string(st.st_mtim.tv_nsec);
    if (S_ISREG(st.st_mode)) v += " " + trajgen::sha256_hex(slurp(p));
    s[p.string()] = v;
  };
  record(root);
  for (const auto& e : fs::recursive_directory_iterator(root)) record(e.path());
  return s;
}

}  // namespace

TEST_CASE("SHA-256 gives the FIPS 180 test vectors") {
  using trajgen::sha256_hex;
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(sha256_hex(std::string(1000000, 'a')) ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // Fed in uneven pieces across block boundaries, the same digest.
  trajgen::Sha256 h;
  const std::string million(1000000, 'a');
  for (size_t at = 0, step = 1; at < million.size(); at += step, step = step % 131 + 7)
    h.update(million.data() + at, std::min(step, million.size() - at));
  CHECK(trajgen::to_hex(h.finish()) == sha256_hex(million));
}

TEST_CASE("a planted shared object in a cache others can write is never loaded") {
  for (const auto mode : {fs::perms::owner_all | fs::perms::group_all | fs::perms::others_all,
                          fs::perms::owner_all | fs::perms::group_all}) {
    const fs::path cache = valid_cache("planted");
    const fs::path marker = cache.parent_path() / "constructor_ran";
    plant(only_entry(cache), marker);
    fs::permissions(cache, mode, fs::perm_options::replace);
    const Run r = solve(cache, cache.parent_path() / "t.json");
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(has(r, cache.string()));
    CHECK(has(r, "lets others write; must be 0700"));
    CHECK_FALSE(fs::exists(marker));
  }
}

TEST_CASE("a cache others can only read (0755, as older trajgen made it) is tightened to 0700 and used") {
  const fs::path cache = valid_cache("readable");
  const std::string so = slurp(only_entry(cache) / "libtg_runtime.so");
  fs::permissions(cache, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                             fs::perms::others_read | fs::perms::others_exec,
                  fs::perm_options::replace);
  const Run r = solve(cache, cache.parent_path() / "t.json");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(mode_of(cache) == 0700);
  CHECK(slurp(only_entry(cache) / "libtg_runtime.so") == so);  // the valid entry was used, not rebuilt
}

TEST_CASE("a cache directory owned by someone else is refused") {
  if (::geteuid() != 0) {
    WARN("not root: cannot give a folder to another user; skipped");
    return;
  }
  const fs::path cache = valid_cache("foreign");
  const fs::path marker = cache.parent_path() / "constructor_ran";
  plant(only_entry(cache), marker);
  REQUIRE(::chown(cache.c_str(), 12345, 12345) == 0);
  const Run r = solve(cache, cache.parent_path() / "t.json");
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK(has(r, cache.string() + ": owned by uid 12345, not you"));
  CHECK_FALSE(fs::exists(marker));
}

TEST_CASE("a symbolic link as the cache directory is refused") {
  const fs::path cache = valid_cache("symlink");
  const fs::path link = cache.parent_path() / "link";
  fs::create_directory_symlink(cache, link);
  const Run r = solve(link, cache.parent_path() / "t.json");
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK(has(r, link.string() + ": is a symbolic link"));
  CHECK_FALSE(fs::exists(cache.parent_path() / "t.json"));
}

TEST_CASE("with no HOME or cache variable the cache is a per-user 0700 folder of TMPDIR") {
  const fs::path tmp = scratch("nohome");
  const std::string env = "env -u HOME -u XDG_CACHE_HOME -u TRAJGEN_CACHE_DIR TMPDIR=" + tmp.string() + " ";
  const std::string command = env + TRAJGEN_BINARY + " solve " + kSpec + " " + kScenario + " -o ";
  const fs::path cache = tmp / ("trajgen-cache-" + std::to_string(::geteuid()));

  const Run r = cli_test::sh(command + (tmp / "t.json").string());
  INFO(r.output);
  CHECK(r.exit_code == 0);
  REQUIRE(fs::is_directory(cache));
  CHECK(mode_of(cache) == 0700);

  // Someone who made that name first, letting others write, does not get it used.
  fs::permissions(cache, fs::perms::all, fs::perm_options::replace);
  const Run again = cli_test::sh(command + (tmp / "t2.json").string());
  INFO(again.output);
  CHECK(again.exit_code == 2);
  CHECK(has(again, cache.string() + ": mode 0777 lets others write"));
}

TEST_CASE("a truncated, empty or bit-flipped shared object is rebuilt and the solve works") {
  const fs::path cache = valid_cache("damaged");
  const fs::path so = only_entry(cache) / "libtg_runtime.so";
  const std::string good = slurp(so);
  const std::string record = slurp(only_entry(cache) / "libtg_runtime.so.sha256");
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x10;
  const std::map<std::string, std::string> damage = {
      {"truncated", good.substr(0, good.size() / 3)}, {"empty", ""}, {"bit-flipped", flipped}};
  for (const auto& [what, bytes] : damage) {
    INFO(what);
    spit(so, bytes);
    const fs::path out = cache.parent_path() / (what + ".json");
    const Run r = solve(cache, out);
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(slurp(out).find("\"status\": \"feasible\"") != std::string::npos);
    CHECK(has(r, "rebuilding"));
    const std::string now = slurp(so);
    CHECK(now != bytes);
    CHECK(trajgen::sha256_hex(now) + "\n" == slurp(only_entry(cache) / "libtg_runtime.so.sha256"));
  }
  CHECK_FALSE(record.empty());
}

TEST_CASE("a read-only cache with a valid entry is used and left untouched") {
  const fs::path cache = valid_cache("readonly");
  const fs::path entry = only_entry(cache);
  // Root ignores these bits; the snapshot below is what shows nothing was written.
  fs::permissions(entry, fs::perms::owner_read | fs::perms::owner_exec, fs::perm_options::replace);
  fs::permissions(cache, fs::perms::owner_read | fs::perms::owner_exec, fs::perm_options::replace);
  const auto before = snapshot(cache);
  const fs::path out = cache.parent_path() / "t.json";
  const Run r = solve(cache, out);
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(slurp(out).find("\"status\": \"feasible\"") != std::string::npos);
  CHECK(snapshot(cache) == before);
  fs::permissions(cache, fs::perms::owner_all, fs::perm_options::replace);
  fs::permissions(entry, fs::perms::owner_all, fs::perm_options::replace);
}

TEST_CASE("a read-only cache without a valid entry says so") {
  const fs::path dir = scratch("readonly_empty");
  const fs::path cache = dir / "cache";
  fs::create_directory(cache);
  fs::permissions(cache, fs::perms::owner_read | fs::perms::owner_exec, fs::perm_options::replace);
  std::string as = "";
  if (::geteuid() == 0) {
    // Root writes anywhere: run as nobody, who owns the cache but cannot write it.
    if (cli_test::sh("setpriv --reuid=65534 --regid=65534 --clear-groups test -x " +
                     std::string(TRAJGEN_BINARY)).exit_code != 0) {
      WARN("root, and nobody cannot run " TRAJGEN_BINARY " (or no setpriv): skipped");
      return;
    }
    REQUIRE(::chown(cache.c_str(), 65534, 65534) == 0);
    fs::permissions(dir, fs::perms::all, fs::perm_options::replace);
    as = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
  }
  const Run run = cli_test::sh(as + "env TMPDIR=" + dir.string() + " TRAJGEN_CACHE_DIR=" + cache.string() + " " +
                               TRAJGEN_BINARY + " solve " + kSpec + " " + kScenario + " -o " +
                               (dir / "t.json").string());
  INFO(run.output);
  CHECK(run.exit_code == 2);
  CHECK(has(run, "runtime cache directory " + cache.string() + ": cannot write a runtime for spec 'ascent_n5'"));
  CHECK(has(run, "holds no valid one"));
  CHECK(fs::is_empty(cache));
}

TEST_CASE("a missing or failing C compiler is named with the reason, exit 2") {
  const fs::path dir = scratch("compiler");
  const Run missing = solve(dir / "cache", dir / "t.json", "CC=/nonexistent");
  INFO(missing.output);
  CHECK(missing.exit_code == 2);
  CHECK(has(missing, "C compiler '/nonexistent' not found"));

  const Run failing = solve(dir / "cache", dir / "t.json", "CC=false");
  INFO(failing.output);
  CHECK(failing.exit_code == 2);
  std::smatch m;
  const std::regex see("C compiler 'false' exited with status 1, see (\\S+)");
  REQUIRE(std::regex_search(failing.output, m, see));
  CHECK(fs::exists(fs::path(m[1].str())));
  CHECK_FALSE(fs::exists(dir / "t.json"));
}

TEST_CASE("a compile error gives its first error line and a log that is still there") {
  const fs::path dir = scratch("compile_error");
  const Run r = solve(dir / "cache", dir / "t.json", "TRAJGEN_CFLAGS='-O2 -Dstatic=('");
  INFO(r.output);
  CHECK(r.exit_code == 2);
  std::smatch m;
  const std::regex line("exited with status [0-9]+, see (\\S+); first error: (.*error.*)");
  REQUIRE(std::regex_search(r.output, m, line));
  const fs::path log = m[1].str();
  REQUIRE(fs::exists(log));
  CHECK(log.parent_path() == dir / "cache");
  CHECK(slurp(log).find(m[2].str()) != std::string::npos);
}

TEST_CASE("staging folders a killed build left behind are removed, a running build's are not") {
  const fs::path dir = scratch("stale");
  const fs::path cache = dir / "cache";
  fs::create_directory(cache);
  fs::permissions(cache, fs::perms::owner_all, fs::perm_options::replace);
  for (const char* name : {".staging-killed", ".old-killed", ".staging-running"}) {
    fs::create_directory(cache / name);
    spit(cache / name / "libtg_runtime.so", "partial");
  }
  const auto two_hours_ago = fs::file_time_type::clock::now() - std::chrono::hours(2);
  fs::last_write_time(cache / ".staging-killed", two_hours_ago);
  fs::last_write_time(cache / ".old-killed", two_hours_ago);
  const Run r = solve(cache, dir / "t.json");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK_FALSE(fs::exists(cache / ".staging-killed"));
  CHECK_FALSE(fs::exists(cache / ".old-killed"));
  CHECK(fs::exists(cache / ".staging-running"));
}

TEST_CASE("a swapped shared object or an entry that is a symbolic link is rebuilt, never loaded") {
  SECTION("object replaced, record left as it was") {
    const fs::path cache = valid_cache("swapped");
    const fs::path marker = cache.parent_path() / "constructor_ran";
    plant(only_entry(cache), marker, false);
    const Run r = solve(cache, cache.parent_path() / "t.json");
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(has(r, "does not match its recorded SHA-256"));
    CHECK_FALSE(fs::exists(marker));
  }
  SECTION("entry folder is a link to a folder with a planted object and its record") {
    const fs::path cache = valid_cache("entrylink");
    const fs::path entry = only_entry(cache);
    const fs::path elsewhere = cache.parent_path() / "elsewhere";
    fs::rename(entry, elsewhere);
    const fs::path marker = cache.parent_path() / "constructor_ran";
    plant(elsewhere, marker);
    fs::create_directory_symlink(elsewhere, entry);
    const Run r = solve(cache, cache.parent_path() / "t.json");
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(has(r, "is a symbolic link"));
    CHECK_FALSE(fs::exists(marker));
    CHECK_FALSE(fs::is_symlink(entry));
    CHECK(fs::exists(elsewhere / "libtg_runtime.so"));  // the link was moved aside, not followed
  }
}
