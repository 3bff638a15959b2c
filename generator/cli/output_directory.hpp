// Writing a whole directory so that a failure leaves nothing half-written:
// fill a sibling staging directory, then swap it into place.
#pragma once
#include <filesystem>
#include <functional>

namespace trajgen {

// Calls fill(staging_dir); on success replaces target by it, on any
// exception removes the staging directory and rethrows (target untouched).
void write_directory_atomically(const std::filesystem::path& target,
                                const std::function<void(const std::filesystem::path&)>& fill);

}  // namespace trajgen
