// Writes one emitted source file (binary mode: the bytes are the contract,
// regeneration is compared byte for byte). The generate command stages its
// output folder and commits it as a whole (spec/output_file.hpp), so this
// writes inside that staging folder only.
#pragma once
#include <filesystem>
#include <string>

namespace trajgen {

// Throws std::runtime_error "<path>: cannot write" when the file cannot be
// opened or written completely.
void write_emitted_file(const std::filesystem::path& path, const std::string& text);

}  // namespace trajgen
