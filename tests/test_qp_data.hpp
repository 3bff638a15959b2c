// Where the Maros-Meszaros set is: $TRAJGEN_MAROS_DIR, else shared/ beside the
// checkout (as the project is laid out, and as CI lays it out), else
// /work/shared. A test that needs it fails with this path if it is missing.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

inline std::filesystem::path maros_meszaros_dir() {
  namespace fs = std::filesystem;
  if (const char* d = std::getenv("TRAJGEN_MAROS_DIR"); d && *d) return d;
  const fs::path beside = fs::path(TRAJGEN_SOURCE_DIR).parent_path() / "shared" / "data" / "maros_meszaros";
  if (fs::exists(beside)) return beside;
  return "/work/shared/data/maros_meszaros";
}

// The extended set: $TRAJGEN_MAROS_EXTENDED_DIR, else maros_meszaros_extended
// beside the small set.
inline std::filesystem::path maros_meszaros_extended_dir() {
  if (const char* d = std::getenv("TRAJGEN_MAROS_EXTENDED_DIR"); d && *d) return d;
  return maros_meszaros_dir().parent_path() / "maros_meszaros_extended";
}

// One row of a set's reference.csv (name, n, m, published optimum).
struct MarosReference {
  std::string name;
  double objective;
};

inline std::vector<MarosReference> maros_references(const std::filesystem::path& dir) {
  std::ifstream in(dir / "reference.csv");
  std::string line;
  std::getline(in, line);  // header
  std::vector<MarosReference> out;
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cols.push_back(c);
    if (cols.size() == 4) out.push_back({cols[0], std::stod(cols[3])});
  }
  return out;
}
