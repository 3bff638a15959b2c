// trajgen library SPEC [-o FILE] [--json]
// The spec's runtime as a shared library, for callers in other languages
// (python/trajgen.py): the same object `trajgen solve` builds, caches and
// loads (host/runtime_library.hpp), so there is one compiler path.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "host/runtime_cache.hpp"
#include "host/runtime_library.hpp"
#include "spec/output_file.hpp"
#include "spec/spec.hpp"

namespace trajgen {

namespace {

const char* kLibraryHelp =
    "usage: trajgen library SPEC [-o FILE] [--json]\n"
    "\n"
    "Builds (on first use; then from the cache, like `trajgen solve`) the runtime for SPEC\n"
    "as a shared library and prints its path. It exports the C API of\n"
    "runtime/tg_runtime.h with the spec's names: <name>_solve_with, <name>_check_input,\n"
    "<name>_workspace_size, <name>_default_settings, ..., and tg_status_name,\n"
    "tg_obstacle_velocity, tg_abi_layout (python/trajgen.py loads it with ctypes).\n"
    "  -o FILE   also copy the library to FILE (atomically; a regular file or a new name)\n"
    "            and print FILE instead of the cached path\n"
    "  --json    print {\"library\", \"name\", \"points\", \"obstacle_capacity\",\n"
    "            \"workspace_bytes\"} instead of the path alone\n"
    "The cached path stays valid until the cache ($TRAJGEN_CACHE_DIR, see README) is cleared.\n"
    "Exit status: 0 success, 2 bad input or a failed build.\n";

// The bytes of the cache entry's object, re-checked against its SHA-256 record.
std::string verified_object_bytes(const RuntimeLibrary& runtime) {
  const auto entry = runtime.library_path().parent_path();
  std::string why;
  const Fd fd = open_verified_entry(entry, why);
  if (!fd.valid()) throw std::runtime_error(fmt::format("{}: not a valid cache entry: {}", entry.string(), why));
  std::string bytes;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = ::pread(fd.get(), buffer, sizeof buffer, static_cast<off_t>(bytes.size()));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0)
      throw std::runtime_error(fmt::format("{}: cannot read: {}", runtime.library_path().string(), std::strerror(errno)));
    if (got == 0) break;
    bytes.append(buffer, static_cast<size_t>(got));
  }
  return bytes;
}

}  // namespace

int run_library_command(const Args& args, std::ostream& out, std::ostream& err) {
  const ParsedArgs a = parse_args(args, {"-o"}, {"--json", "--help", "-h"});
  if (a.has("--help") || a.has("-h")) {
    out << kLibraryHelp;
    return 0;
  }
  if (a.positional.size() != 1) {
    err << "trajgen library: expected SPEC (try trajgen library --help)\n";
    return 2;
  }
  Spec spec;
  try {
    spec = load_spec(a.positional[0]);
  } catch (const InputError& e) {
    err << "trajgen library: " << e.what() << "\n";
    return 2;
  }
  if (a.has("-o")) check_output_file(a.value("-o"));
  const RuntimeLibrary runtime(spec);  // builds or finds the cached object, loads it, checks its sizes
  std::string path = runtime.library_path().string();
  if (a.has("-o")) {
    OutputSet outputs;
    outputs.stage_file(a.value("-o"), verified_object_bytes(runtime));
    outputs.commit();
    path = a.value("-o");
  }
  if (a.has("--json")) {
    const nlohmann::json j = {{"library", path},
                              {"name", spec.name},
                              {"points", runtime.points()},
                              {"obstacle_capacity", runtime.obstacle_capacity()},
                              {"workspace_bytes", runtime.workspace_bytes()}};
    out << j.dump(2) << "\n";
  } else {
    out << path << "\n";
  }
  return 0;
}

}  // namespace trajgen
