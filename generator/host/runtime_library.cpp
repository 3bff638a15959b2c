#include "host/runtime_library.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "host/runtime_cache.hpp"
#include "qp/c_compiler.hpp"
#include "qp/embedded_files.hpp"
#include "model/generate_problem.hpp"

extern char** environ;

namespace trajgen {

namespace fs = std::filesystem;

namespace {
// No fused multiply-adds: the shared object gives the bits a flight build
// with trajgen_add_solver gives (runtime/tg_math.h).
constexpr const char* kSameBitsFlag = "-ffp-contract=off";
}  // namespace

namespace {

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// FNV-1a: a stable content hash for the cache key (not for security; the
// loaded bytes are checked with SHA-256).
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

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// The program the way the shell would find it, or "" with the reason in why.
std::string find_program(const std::string& name, std::string& why) {
  const auto usable = [](const fs::path& p) {
    struct stat st;
    return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
  };
  if (name.find('/') != std::string::npos) {
    if (usable(name)) return name;
    why = ::access(name.c_str(), F_OK) == 0 ? "is not an executable file" : "not found";
    return "";
  }
  const char* env = std::getenv("PATH");
  std::istringstream path(env ? env : "/usr/bin:/bin");
  for (std::string dir; std::getline(path, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (usable(candidate)) return candidate.string();
  }
  why = "not found on PATH";
  return "";
}

// The first line of the log that reports an error, or "".
std::string first_error(const fs::path& log) {
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);)
    if (line.find("error") != std::string::npos) return line;
  return "";
}

// Runs argv with stdout and stderr into log; throws, naming the compiler as
// CC gave it, if it cannot be found, does not exit 0 or writes no object.
// The log of a failure is moved to kept_log.
void run_compiler(const std::vector<std::string>& argv, const fs::path& object, const fs::path& log,
                  const fs::path& kept_log) {
  const std::string cc = c_compiler();
  std::string why;
  const std::string program = find_program(argv.at(0), why);
  if (program.empty())
    throw std::runtime_error(fmt::format("C compiler '{}' {} (set CC to a C compiler)", cc, why));
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    throw std::runtime_error(fmt::format("C compiler '{}' cannot be run: {}", cc, std::strerror(spawned)));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::error_code ec;
  const bool wrote = fs::file_size(object, ec) > 0 && !ec;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && wrote) return;
  // Keep the log beside the cache: the staging folder is removed on the way out.
  fs::rename(log, kept_log, ec);
  const fs::path shown = ec ? log : kept_log;
  const std::string first = first_error(shown);
  const std::string how =
      !WIFEXITED(status)          ? fmt::format("was killed by signal {}", WTERMSIG(status))
      : WEXITSTATUS(status) != 0 ? fmt::format("exited with status {}", WEXITSTATUS(status))
                                 : std::string("exited with status 0 but wrote no shared object");
  throw std::runtime_error(fmt::format("compiling the runtime failed: C compiler '{}' {}, see {}{}", cc, how,
                                       shown.string(), first.empty() ? "" : "; first error: " + first));
}

// A private folder under parent, removed with everything in it on destruction.
struct TempDir {
  fs::path path;
  int error = 0;  // errno of mkdtemp when path is empty
  explicit TempDir(const fs::path& parent, const std::string& prefix) {
    std::string pattern = (parent / (prefix + "XXXXXX")).string();
    if (::mkdtemp(pattern.data())) path = pattern;
    else error = errno;
  }
  ~TempDir() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

template <typename F>
F symbol(void* handle, const char* name, const fs::path& path) {
  void* s = dlsym(handle, name);
  if (!s) throw std::runtime_error(fmt::format("{}: has no symbol {}", path.string(), name));
  return reinterpret_cast<F>(s);
}


// Does this runtime source include a spec's generated headers (compiled per
// spec: tg_scp.c), as cmake/TrajgenSolver.cmake's _trajgen_runtime_sources tells?
bool includes_spec_headers(const fs::path& file) {
  std::istringstream in(read_file(file));
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] != '#') continue;
    for (const char* h : {"\"tg_names.h\"", "\"tg_layout.h\"", "\"tg_qp.h\""})
      if (line.find("include", first) != std::string::npos && line.find(h, first) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

RuntimeObject build_and_load_runtime(const std::string& name, RuntimeKind kind,
                                     const std::function<void(const fs::path&)>& generate) {
  RuntimeObject loaded;
  const bool ocp = kind == RuntimeKind::ocp;
  const fs::path cache = runtime_cache_dir();
  secure_cache_dir(cache);

  // Generate outside the cache (a read-only cache with a valid entry must
  // stay untouched); the cache key is everything that goes into the object.
  const TempDir generation(fs::temp_directory_path(), "trajgen-generate-");
  if (generation.path.empty())
    throw std::runtime_error(fmt::format("{}: cannot create a temporary folder: {}",
                                         fs::temp_directory_path().string(), std::strerror(generation.error)));
  const fs::path generated_dir = generation.path / "generated";
  fs::create_directories(generated_dir);
  generate(generated_dir);
  // The runtime sources this tool was built with (embedded: no source tree
  // is needed at run time); runtime/ocp/ holds the OCP's spec-dependent ones.
  const fs::path runtime_dir = generation.path / "runtime";
  fs::create_directories(runtime_dir / "ocp");
  for (const EmbeddedFile* f : embedded_folder("runtime")) {
    std::ofstream out(generation.path / f->path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(f->data), static_cast<std::streamsize>(f->size));
    if (!out.flush()) throw std::runtime_error(fmt::format("{}: cannot write", (generation.path / f->path).string()));
  }
  // What is compiled: the generated folder; for a geometric spec every
  // runtime source of runtime/, for an OCP spec runtime/ocp/ and the
  // spec-independent sources of runtime/ (not tg_scp.c, which needs a
  // geometric folder).
  const auto sources = [ocp](const fs::path& generated, const fs::path& rt) {
    std::vector<fs::path> files = sorted_files(generated, {".c"});
    for (const auto& f : sorted_files(rt, {".c"}))
      if (!ocp || !includes_spec_headers(f)) files.push_back(f);
    if (ocp)
      for (const auto& f : sorted_files(rt / "ocp", {".c"})) files.push_back(f);
    return files;
  };

  unsigned long long h = 14695981039346656037ULL;
  hash_bytes(h, c_compiler() + " " + kSameBitsFlag + " " + c_flags());
  for (const auto& f : sorted_files(generated_dir, {".c", ".h"})) hash_bytes(h, f.filename().string() + read_file(f));
  const auto runtime = sorted_files(runtime_dir, {".c", ".h"});
  for (const auto& f : runtime) hash_bytes(h, f.filename().string() + read_file(f));
  if (ocp)
    for (const auto& f : sorted_files(runtime_dir / "ocp", {".c", ".h"}))
      hash_bytes(h, "ocp/" + f.filename().string() + read_file(f));
  const fs::path entry = cache / fmt::format("{}-{:016x}", name, h);
  loaded.path = entry / kRuntimeObject;
  std::string why;
  Fd object = open_verified_entry(entry, why);
  if (!object.valid()) {
    if (why != "absent") std::cerr << "trajgen: rebuilding " << entry.string() << ": " << why << "\n";
    remove_stale_staging(cache);
    const TempDir staging(cache, ".staging-");
    if (staging.path.empty())
      throw std::runtime_error(fmt::format(
          "runtime cache directory {}: cannot write a runtime for spec '{}' ({}) and it holds no valid one ({}: {})",
          cache.string(), name, std::strerror(staging.error), entry.filename().string(), why));
    // Compile the copy that is kept in the entry, so the object's recorded
    // sources are beside it.
    fs::copy(generated_dir, staging.path / "generated", fs::copy_options::recursive);
    fs::copy(runtime_dir, staging.path / "runtime", fs::copy_options::recursive);
    std::vector<std::string> argv = words(c_compiler());
    argv.push_back("-std=c99");
    argv.push_back(kSameBitsFlag);
    const auto flags = words(c_flags());
    argv.insert(argv.end(), flags.begin(), flags.end());
    argv.insert(argv.end(), {"-fPIC", "-shared", "-I" + (staging.path / "generated").string(),
                             "-I" + (staging.path / "runtime").string()});
    if (ocp) argv.push_back("-I" + (staging.path / "runtime" / "ocp").string());
    for (const auto& f : sources(staging.path / "generated", staging.path / "runtime")) argv.push_back(f.string());
    const fs::path built = staging.path / kRuntimeObject;
    argv.insert(argv.end(), {"-o", built.string(), "-lm"});
    const fs::path kept_log = cache / (entry.filename().string() + ".compile.log");
    run_compiler(argv, built, staging.path / "compile.log", kept_log);
    seal_entry(staging.path);
    install_entry(staging.path, entry);  // false: another process installed it; checked below
    std::error_code ec;
    fs::remove(kept_log, ec);  // a failure of an earlier attempt, now stale
    object = open_verified_entry(entry, why);
    if (!object.valid()) throw std::runtime_error(fmt::format("{}: freshly built entry is not valid: {}", entry.string(), why));
  }

  // Load through the descriptor whose bytes were just hashed, so the file
  // cannot be swapped between the check and the load.
  const std::string by_fd = fmt::format("/proc/self/fd/{}", object.get());
  const bool have_proc = ::access(by_fd.c_str(), F_OK) == 0;
  loaded.handle = dlopen(have_proc ? by_fd.c_str() : loaded.path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!loaded.handle) throw std::runtime_error(fmt::format("cannot load {}: {}", loaded.path.string(), dlerror()));
  return loaded;
}

void* runtime_symbol(void* handle, const std::string& name, const fs::path& path) {
  return reinterpret_cast<void*>(symbol<void (*)(void)>(handle, name.c_str(), path));
}

RuntimeLibrary::RuntimeLibrary(const Spec& spec) {
  const RuntimeObject loaded =
      build_and_load_runtime(spec.name, RuntimeKind::geometric, [&spec](const fs::path& dir) { generate_problem(spec, dir); });
  handle_ = loaded.handle;
  path_ = loaded.path;
  // The spec's entry points carry its name (generated/<name>/tg_names.h);
  // tg_status_name is spec-independent (runtime/tg_common.c).
  const auto spec_symbol = [&spec](const char* rest) { return spec.name + "_" + rest; };
  points_ = symbol<int (*)(void)>(handle_, spec_symbol("points").c_str(), path_);
  capacity_ = symbol<int (*)(void)>(handle_, spec_symbol("obstacle_capacity").c_str(), path_);
  default_settings_ = symbol<decltype(default_settings_)>(handle_, spec_symbol("default_settings").c_str(), path_);
  workspace_size_ = symbol<decltype(workspace_size_)>(handle_, spec_symbol("workspace_size").c_str(), path_);
  solve_with_ = symbol<decltype(solve_with_)>(handle_, spec_symbol("solve_with").c_str(), path_);
  workspace_.assign(workspace_size_() / sizeof(double) + 1, 0.0);
  status_name_ = symbol<const char* (*)(int)>(handle_, "tg_status_name", path_);
  if (points_() != spec.points || capacity_() != spec.obstacle_capacity)
    throw std::runtime_error(path_.string() + ": was built for another spec");
}

RuntimeLibrary::~RuntimeLibrary() {
  if (handle_) dlclose(handle_);
}

}  // namespace trajgen
