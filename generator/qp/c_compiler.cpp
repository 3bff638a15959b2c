#include "qp/c_compiler.hpp"

#include <cstdlib>

#ifndef TRAJGEN_DEFAULT_CFLAGS
#error "TRAJGEN_DEFAULT_CFLAGS comes from CMakeLists.txt"
#endif

namespace trajgen {
namespace {

std::string from_environment(const char* name, const char* otherwise) {
  const char* value = std::getenv(name);
  return value && *value ? value : otherwise;
}

}  // namespace

std::string c_compiler() { return from_environment("CC", "cc"); }

std::string c_flags() { return from_environment("TRAJGEN_CFLAGS", TRAJGEN_DEFAULT_CFLAGS); }

}  // namespace trajgen
