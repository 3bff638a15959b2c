// The compiled runtime of one spec, loaded into the host: `trajgen solve`
// generates the spec's C files, compiles them with the runtime sources into a
// shared object (cached by content hash, host/runtime_cache.hpp), and calls it
// through its C ABI (docs/architecture.md, Contract 3).
#pragma once
#include <filesystem>
#include <functional>
#include <string>

#include "spec/spec.hpp"

#include <vector>

#include "tg_runtime.h"

namespace trajgen {

// A runtime shared object built into the cache and loaded (dlopen handle).
struct RuntimeObject {
  void* handle = nullptr;
  std::filesystem::path path;
};
// geometric: the generated folder with every source of runtime/; ocp: the
// generated OCP folder with runtime/ocp/ and runtime/'s spec-independent
// sources (generator/host/ocp_runtime_library.hpp).
enum class RuntimeKind { geometric, ocp };
// The one build path of both kinds: generate(dir) writes the spec's
// generated folder, which is compiled with the embedded runtime sources
// ($CC, cached by content hash under runtime_cache_dir(), name-<hash>) and
// loaded. Throws std::runtime_error naming the reason (the constructor of
// RuntimeLibrary below lists them).
RuntimeObject build_and_load_runtime(const std::string& name, RuntimeKind kind,
                                     const std::function<void(const std::filesystem::path&)>& generate);
// dlsym, throwing "<path>: has no symbol <name>".
void* runtime_symbol(void* handle, const std::string& name, const std::filesystem::path& path);

class RuntimeLibrary {
 public:
  // Generates, compiles (unless cached) and loads the runtime for spec.
  // Throws std::runtime_error naming the reason: an unsafe cache directory,
  // a read-only cache without a valid entry, a missing or failing compiler
  // (with the kept log's path and its first error line).
  explicit RuntimeLibrary(const Spec& spec);
  ~RuntimeLibrary();
  RuntimeLibrary(const RuntimeLibrary&) = delete;
  RuntimeLibrary& operator=(const RuntimeLibrary&) = delete;

  int points() const { return points_(); }
  int obstacle_capacity() const { return capacity_(); }
  tg_scp_settings default_settings() const {
    tg_scp_settings s{};
    default_settings_(&s);
    return s;
  }
  // Solves in this object's own workspace (so not from two threads at once).
  int solve(const tg_scenario* scenario, const tg_scp_settings& settings, tg_point* points,
            tg_solve_info* info, tg_qp_observer observer, void* ctx) const {
    return solve_with_(workspace_.data(), workspace_.size() * sizeof(double), &settings, scenario,
                       points, info, observer, ctx);
  }
  std::string status_name(int status) const { return status_name_(status); }
  // Bytes of the caller-owned workspace <name>_solve_with needs.
  size_t workspace_bytes() const { return workspace_size_(); }
  const std::filesystem::path& library_path() const { return path_; }

 private:
  void* handle_ = nullptr;
  std::filesystem::path path_;
  int (*points_)(void) = nullptr;
  int (*capacity_)(void) = nullptr;
  void (*default_settings_)(tg_scp_settings*) = nullptr;
  size_t (*workspace_size_)(void) = nullptr;
  int (*solve_with_)(void*, size_t, const tg_scp_settings*, const tg_scenario*, tg_point*,
                     tg_solve_info*, tg_qp_observer, void*) = nullptr;
  mutable std::vector<double> workspace_;  // caller-owned memory of tg_solve_with
  const char* (*status_name_)(int) = nullptr;
};

}  // namespace trajgen
