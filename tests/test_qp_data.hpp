// Where the Maros-Meszaros set is: $TRAJGEN_MAROS_DIR, else shared/ beside the
// checkout (as the project is laid out, and as CI lays it out), else
// /work/shared. A test that needs it fails with this path if it is missing.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <string>

inline std::filesystem::path maros_meszaros_dir() {
  namespace fs = std::filesystem;
  if (const char* d = std::getenv("TRAJGEN_MAROS_DIR"); d && *d) return d;
  const fs::path beside = fs::path(TRAJGEN_SOURCE_DIR).parent_path() / "shared" / "data" / "maros_meszaros";
  if (fs::exists(beside)) return beside;
  return "/work/shared/data/maros_meszaros";
}
