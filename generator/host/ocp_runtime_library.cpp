#include "host/ocp_runtime_library.hpp"

#include <dlfcn.h>

#include <stdexcept>

#include "host/runtime_library.hpp"
#include "ocp/generate_ocp.hpp"

namespace trajgen {

OcpRuntimeLibrary::OcpRuntimeLibrary(const OcpSpec& spec) {
  const RuntimeObject loaded = build_and_load_runtime(
      spec.name, RuntimeKind::ocp, [&spec](const std::filesystem::path& dir) { (void)ocp::generate_ocp(spec, dir); });
  handle_ = loaded.handle;
  path_ = loaded.path;
  // The entry points carry the spec's name (generated/<name>/tg_names.h).
  const auto sym = [&](const char* rest) { return runtime_symbol(handle_, spec.name + "_" + rest, path_); };
  nodes_ = reinterpret_cast<decltype(nodes_)>(sym("ocp_nodes"));
  workspace_size_ = reinterpret_cast<decltype(workspace_size_)>(sym("ocp_workspace_size"));
  default_settings_ = reinterpret_cast<decltype(default_settings_)>(sym("ocp_default_settings"));
  solve_with_ = reinterpret_cast<decltype(solve_with_)>(sym("ocp_solve_with"));
  status_name_ = reinterpret_cast<decltype(status_name_)>(sym("ocp_status_name"));
  workspace_.assign(workspace_size_() / sizeof(double) + 1, 0.0);
  if (nodes_() != spec.nodes + 1) throw std::runtime_error(path_.string() + ": was built for another spec");
}

OcpRuntimeLibrary::~OcpRuntimeLibrary() {
  if (handle_) dlclose(handle_);
}

int OcpRuntimeLibrary::solve(const tg_scenario& sc, const tg_ocp_settings& settings, const std::vector<tg_point>& warm,
                             std::vector<tg_point>& nodes, tg_ocp_info& info) const {
  nodes.assign(static_cast<size_t>(nodes_()), tg_point{});
  info = tg_ocp_info{};
  return solve_with_(workspace_.data(), workspace_.size() * sizeof(double), &settings, &sc,
                     warm.empty() ? nullptr : warm.data(), static_cast<int>(warm.size()), nodes.data(), &info);
}

}  // namespace trajgen
