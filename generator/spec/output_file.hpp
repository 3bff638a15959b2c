// Writing the outputs of a command so that none is half-written or wrongly
// replaced. A file target must be a regular file or a new name in an existing
// folder: a symbolic link, device, FIFO, socket or directory is refused (as
// root, renaming onto /dev/null would replace the system's /dev/null). The
// content goes to a temporary beside the target, is fsync'ed, takes the mode
// (and, where allowed, the owner) of the file it replaces and is renamed into
// place. The outputs of one command are staged first and committed together,
// so a failing one leaves none of them behind. Errors are InputError
// "<path>: cannot write (<reason>)".
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

namespace trajgen {

// Refuses a target that write_file_atomically would refuse, without writing
// (so a command can refuse before a long computation).
void check_output_file(const std::string& path);

// Which entries of an existing output folder may be replaced with it.
using OwnEntry = std::function<bool(const std::string& name)>;

// Refuses a folder target that OutputSet::stage_directory would refuse.
void check_output_directory(const std::string& path, const OwnEntry& own_entry);

class OutputSet {
 public:
  OutputSet() = default;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  // Removes everything staged and not committed.
  ~OutputSet();

  void stage_file(const std::string& path, const std::string& contents);
  // j as write_json_atomically writes it (2-space indent, final newline).
  void stage_json(const std::string& path, const nlohmann::json& j);
  // A folder replaced as a whole: path must be absent or a real directory
  // (not a link) whose entries all satisfy own_entry, so a mistaken target
  // such as a home folder is refused, not replaced. Returns the empty
  // staging folder beside it, to be filled before commit().
  std::filesystem::path stage_directory(const std::string& path, const OwnEntry& own_entry);
  // Checks every target again, then renames all into place in staging order.
  void commit();

 private:
  struct Staged {
    std::string target;     // as given: renamed onto
    std::string normal;     // absolute, normalised: one target given twice
    std::string temporary;  // the staged file or folder beside target
    bool directory;
    OwnEntry own_entry;  // directories only
  };
  void claim(const std::string& path);
  std::vector<Staged> staged_;
};

// One file on its own.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace trajgen
