// The templates/ and runtime/ sources the tool was built with, embedded in
// the binary (cmake/embed_files.cmake), so that an installed trajgen needs
// no source tree: `generate` fills the templates, `solve` compiles the
// runtime from them. TRAJGEN_TEMPLATE_DIR still overrides the templates.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace trajgen {

struct EmbeddedFile {
  const char* path;  // relative to the source tree: "templates/tg_qp.h.in", "runtime/tg_scp.c"
  const unsigned char* data;
  std::size_t size;
};

const EmbeddedFile* embedded_files_begin();
const EmbeddedFile* embedded_files_end();

// The file's bytes, or nullptr when nothing of that path is embedded.
inline const EmbeddedFile* find_embedded(const std::string& path) {
  for (const EmbeddedFile* f = embedded_files_begin(); f != embedded_files_end(); ++f)
    if (path == f->path) return f;
  return nullptr;
}

inline std::string embedded_text(const EmbeddedFile& f) {
  return std::string(reinterpret_cast<const char*>(f.data), f.size);
}

// The embedded files under folder/ ("runtime"), in path order.
inline std::vector<const EmbeddedFile*> embedded_folder(const std::string& folder) {
  std::vector<const EmbeddedFile*> out;
  const std::string prefix = folder + "/";
  for (const EmbeddedFile* f = embedded_files_begin(); f != embedded_files_end(); ++f)
    if (std::string(f->path).compare(0, prefix.size(), prefix) == 0) out.push_back(f);
  return out;
}

}  // namespace trajgen
