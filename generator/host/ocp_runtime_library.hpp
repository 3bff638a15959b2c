// The compiled OCP runtime of one ocp_lgl spec, loaded into the host: the
// spec's generated folder (generate_ocp) compiled with runtime/ocp/ and the
// spec-independent runtime, cached and loaded by the same machinery as the
// geometric runtime (build_and_load_runtime, host/runtime_library.hpp);
// called through tg_ocp_solve_with (runtime/ocp/tg_ocp_solve.h).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "spec/ocp_spec.hpp"

extern "C" {
#include "tg_ocp_types.h"
#include "tg_types.h"
}

namespace trajgen {

class OcpRuntimeLibrary {
 public:
  // Generates, compiles (unless cached) and loads; throws std::runtime_error
  // naming the reason, as RuntimeLibrary does.
  explicit OcpRuntimeLibrary(const OcpSpec& spec);
  ~OcpRuntimeLibrary();
  OcpRuntimeLibrary(const OcpRuntimeLibrary&) = delete;
  OcpRuntimeLibrary& operator=(const OcpRuntimeLibrary&) = delete;

  int nodes() const { return nodes_(); }  // N + 1
  tg_ocp_settings default_settings() const {
    tg_ocp_settings s{};
    default_settings_(&s);
    return s;
  }
  // Cold start when warm is empty. Fills nodes (resized to N + 1) and info;
  // returns info.status. Uses this object's workspace (one solve at a time).
  int solve(const tg_scenario& sc, const tg_ocp_settings& settings, const std::vector<tg_point>& warm,
            std::vector<tg_point>& nodes, tg_ocp_info& info) const;
  std::string status_name(int status) const { return status_name_(status); }
  const std::filesystem::path& library_path() const { return path_; }

 private:
  void* handle_ = nullptr;
  std::filesystem::path path_;
  int (*nodes_)(void) = nullptr;
  size_t (*workspace_size_)(void) = nullptr;
  void (*default_settings_)(tg_ocp_settings*) = nullptr;
  int (*solve_with_)(void*, size_t, const tg_ocp_settings*, const tg_scenario*, const tg_point*, int, tg_point*,
                     tg_ocp_info*) = nullptr;
  const char* (*status_name_)(int) = nullptr;
  mutable std::vector<double> workspace_;
};

}  // namespace trajgen
