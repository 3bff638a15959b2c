#include "cli/runtime_library.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "model/generate_problem.hpp"

namespace trajgen {

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// FNV-1a: a stable content hash for the cache key (not for security).
void hash_bytes(unsigned long long& h, const std::string& bytes) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
}

std::vector<fs::path> sorted_files(const fs::path& dir, const std::vector<std::string>& extensions) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && std::find(extensions.begin(), extensions.end(), ext) != extensions.end())
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string compiler() {
  const char* cc = std::getenv("CC");
  return (cc && *cc) ? cc : "cc";
}

// Optimisation flags for the runtime's shared object: $TRAJGEN_CFLAGS, else
// -O2 (what the benchmarks quote).
std::string optimisation_flags() {
  const char* f = std::getenv("TRAJGEN_CFLAGS");
  return (f && *f) ? f : "-O2";
}

template <typename F>
F symbol(void* handle, const char* name, const fs::path& path) {
  void* s = dlsym(handle, name);
  if (!s) throw std::runtime_error(fmt::format("{}: has no symbol {}", path.string(), name));
  return reinterpret_cast<F>(s);
}

}  // namespace

fs::path runtime_cache_dir() {
  if (const char* d = std::getenv("TRAJGEN_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return fs::path(d) / "trajgen";
  if (const char* d = std::getenv("HOME"); d && *d) return fs::path(d) / ".cache" / "trajgen";
  return fs::temp_directory_path() / "trajgen-cache";
}

RuntimeLibrary::RuntimeLibrary(const Spec& spec) {
  const fs::path runtime_dir = fs::path(TRAJGEN_SOURCE_DIR) / "runtime";
  const fs::path cache = runtime_cache_dir();
  fs::create_directories(cache);

  // Generate into a private staging folder; the cache key is everything
  // that goes into the shared object.
  const fs::path staging = cache / fmt::format("staging-{}", ::getpid());
  struct RemoveOnExit {
    fs::path dir;
    ~RemoveOnExit() { std::error_code ec; fs::remove_all(dir, ec); }
  } cleanup{staging};
  fs::remove_all(staging);
  fs::create_directories(staging / "generated");
  generate_problem(spec, staging / "generated");

  unsigned long long h = 14695981039346656037ULL;
  hash_bytes(h, compiler() + " " + optimisation_flags());
  const auto generated = sorted_files(staging / "generated", {".c", ".h"});
  const auto runtime = sorted_files(runtime_dir, {".c", ".h"});
  for (const auto& f : generated) hash_bytes(h, f.filename().string() + read_file(f));
  for (const auto& f : runtime) hash_bytes(h, f.filename().string() + read_file(f));
  const fs::path entry = cache / fmt::format("{}-{:016x}", spec.name, h);
  path_ = entry / "libtg_runtime.so";

  if (!fs::exists(path_)) {
    std::string cmd = compiler() + " -std=c99 " + optimisation_flags() + " -fPIC -shared";
    cmd += " -I" + shell_quote((staging / "generated").string()) + " -I" + shell_quote(runtime_dir.string());
    for (const auto& f : generated)
      if (f.extension() == ".c") cmd += " " + shell_quote(f.string());
    for (const auto& f : runtime)
      if (f.extension() == ".c") cmd += " " + shell_quote(f.string());
    const fs::path tmp = staging / "libtg_runtime.so";
    const fs::path log = staging / "compile.log";
    cmd += " -o " + shell_quote(tmp.string()) + " -lm > " + shell_quote(log.string()) + " 2>&1";
    if (std::system(cmd.c_str()) != 0) {
      std::string first = "see " + log.string();
      std::ifstream in(log);
      std::string line;
      while (std::getline(in, line))
        if (line.find("error") != std::string::npos) { first = line; break; }
      throw std::runtime_error("compiling the runtime failed: " + first);
    }
    fs::create_directories(entry);
    fs::copy(staging / "generated", entry / "generated", fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    fs::rename(tmp, path_);  // last, so a present .so is always complete
  }

  handle_ = dlopen(path_.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) throw std::runtime_error(fmt::format("cannot load {}: {}", path_.string(), dlerror()));
  points_ = symbol<int (*)(void)>(handle_, "tg_points", path_);
  capacity_ = symbol<int (*)(void)>(handle_, "tg_obstacle_capacity", path_);
  default_settings_ = symbol<decltype(default_settings_)>(handle_, "tg_default_settings", path_);
  workspace_size_ = symbol<decltype(workspace_size_)>(handle_, "tg_workspace_size", path_);
  solve_with_ = symbol<decltype(solve_with_)>(handle_, "tg_solve_with", path_);
  workspace_.assign(workspace_size_() / sizeof(double) + 1, 0.0);
  status_name_ = symbol<const char* (*)(int)>(handle_, "tg_status_name", path_);
  if (points_() != spec.points || capacity_() != spec.obstacle_capacity)
    throw std::runtime_error(path_.string() + ": was built for another spec");
}

RuntimeLibrary::~RuntimeLibrary() {
  if (handle_) dlclose(handle_);
}

}  // namespace trajgen
