#include "spec/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fmt/format.h>

#include "spec/json_reader.hpp"
#include "spec/spec.hpp"
#include "spec/trajectory.hpp"

namespace trajgen {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& reason) {
  throw InputError(fmt::format("{}: cannot write ({})", path, reason));
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int error_number) {
  refuse(path, what + ": " + std::strerror(error_number));
}

// Unique within this process and, with the pid, across processes.
std::string unique_suffix() {
  static std::atomic<unsigned> counter{0};
  return fmt::format("{}.{}", static_cast<long>(::getpid()), counter++);
}

std::string kind_of(mode_t mode) {
  if (S_ISLNK(mode)) return "it is a symbolic link, not a regular file";
  if (S_ISDIR(mode)) return "it is a directory";
  if (S_ISCHR(mode)) return "it is a character device, not a regular file";
  if (S_ISBLK(mode)) return "it is a block device, not a regular file";
  if (S_ISFIFO(mode)) return "it is a FIFO, not a regular file";
  if (S_ISSOCK(mode)) return "it is a socket, not a regular file";
  return "it is not a regular file";
}

// A new name needs an existing folder to go into.
void require_parent_folder(const std::string& path) {
  fs::path parent = fs::path(path).parent_path();
  const std::string folder = parent.empty() ? std::string(".") : parent.string();
  struct stat info {};
  if (::stat(folder.c_str(), &info) != 0 || !S_ISDIR(info.st_mode))
    refuse(path, fmt::format("folder {} does not exist", folder));
}

// True (and info filled) when path is an existing regular file, false when
// it is a new name; refuses anything else. lstat: a link is seen as a link.
bool inspect_file_target(const std::string& path, struct stat& info) {
  if (::lstat(path.c_str(), &info) == 0) {
    if (S_ISREG(info.st_mode)) return true;
    refuse(path, kind_of(info.st_mode) + "; refusing to replace it");
  }
  if (errno != ENOENT) fail(path, "inspect", errno);
  require_parent_folder(path);
  return false;
}

void write_temporary(const std::string& target, const std::string& temporary, const std::string& contents,
                     const struct stat* replaced) {
  // O_EXCL | O_NOFOLLOW: never write through something already there.
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) fail(target, "create " + temporary, errno);
  int error_number = 0;
  for (std::size_t done = 0; done < contents.size() && error_number == 0;) {
    const ssize_t put = ::write(fd, contents.data() + done, contents.size() - done);
    if (put < 0 && errno != EINTR) error_number = errno;
    if (put > 0) done += static_cast<std::size_t>(put);
  }
  if (error_number == 0 && replaced) {
    // Only root may give a file away; anyone else keeps their own owner.
    if (::fchown(fd, replaced->st_uid, replaced->st_gid) != 0) {
    }
    // After fchown, which clears set-id bits.
    if (::fchmod(fd, replaced->st_mode & 07777) != 0) error_number = errno;
  }
  // Data on disk before the rename makes it visible, so a crash cannot
  // leave an empty file under the final name.
  if (error_number == 0 && ::fsync(fd) != 0) error_number = errno;
  if (::close(fd) != 0 && error_number == 0) error_number = errno;
  if (error_number != 0) {
    ::unlink(temporary.c_str());
    fail(target, "write", error_number);
  }
}

// fs::absolute without a trailing slash, so "out/" and "out" are one target.
std::string normal_target(const std::string& path) {
  fs::path absolute = fs::absolute(path).lexically_normal();
  if (!absolute.has_filename() && absolute.has_parent_path()) absolute = absolute.parent_path();
  return absolute.string();
}

void commit_directory(const std::string& target, const std::string& staging) {
  struct stat info {};
  std::error_code ignored;
  if (::lstat(target.c_str(), &info) != 0) {
    if (::rename(staging.c_str(), target.c_str()) != 0) fail(target, "rename " + staging, errno);
    return;
  }
#ifdef RENAME_EXCHANGE
  // One atomic swap; staging then holds the old folder.
  if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(staging, ignored);
    return;
  }
#endif
  const std::string previous = target + ".old-" + unique_suffix();
  if (::rename(target.c_str(), previous.c_str()) != 0) fail(target, "rename to " + previous, errno);
  if (::rename(staging.c_str(), target.c_str()) != 0) {
    const int error_number = errno;
    ::rename(previous.c_str(), target.c_str());
    fail(target, "rename " + staging, error_number);
  }
  fs::remove_all(previous, ignored);
}

}  // namespace

void check_output_file(const std::string& path) {
  struct stat info {};
  inspect_file_target(path, info);
}

void check_output_directory(const std::string& path, const OwnEntry& own_entry) {
  struct stat info {};
  if (::lstat(path.c_str(), &info) != 0) {
    if (errno != ENOENT) fail(path, "inspect", errno);
    require_parent_folder(normal_target(path));
    return;
  }
  if (!S_ISDIR(info.st_mode))
    refuse(path, (S_ISREG(info.st_mode) ? std::string("it is a file, not a folder") : kind_of(info.st_mode)) +
                     "; refusing to replace it");
  std::error_code ec;
  for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!own_entry(name))
      refuse(path, fmt::format("it holds {}, which this command does not write; refusing to replace the "
                               "folder: remove that or choose another folder", printable_key(name)));
  }
  if (ec) fail(path, "list", ec.value());
}

OutputSet::~OutputSet() {
  for (const Staged& s : staged_) {
    std::error_code ignored;
    if (s.directory)
      fs::remove_all(s.temporary, ignored);
    else
      ::unlink(s.temporary.c_str());
  }
}

void OutputSet::claim(const std::string& path) {
  const std::string target = normal_target(path);
  for (const Staged& s : staged_)
    if (s.normal == target) refuse(path, "given for two outputs of one command");
}

void OutputSet::stage_file(const std::string& path, const std::string& contents) {
  claim(path);
  struct stat info {};
  const bool replaces = inspect_file_target(path, info);
  const std::string temporary = fmt::format("{}.tmp.{}", path, unique_suffix());
  write_temporary(path, temporary, contents, replaces ? &info : nullptr);
  staged_.push_back({path, normal_target(path), temporary, false, {}});
}

void OutputSet::stage_json(const std::string& path, const nlohmann::json& j) {
  std::string text;
  try {
    text = j.dump(2) + "\n";
  } catch (const nlohmann::json::exception& e) {  // e.g. a string that is not UTF-8
    refuse(path, e.what());
  }
  stage_file(path, text);
}

fs::path OutputSet::stage_directory(const std::string& path, const OwnEntry& own_entry) {
  claim(path);
  check_output_directory(path, own_entry);
  const std::string target = normal_target(path);
  const std::string staging = target + ".partial-" + unique_suffix();
  if (::mkdir(staging.c_str(), 0777) != 0) fail(path, "create " + staging, errno);
  staged_.push_back({target, target, staging, true, own_entry});
  return staging;
}

void OutputSet::commit() {
  // Targets may have changed during a long computation: nothing is renamed
  // unless all are still acceptable.
  for (const Staged& s : staged_) {
    if (s.directory) {
      check_output_directory(s.target, s.own_entry);
    } else {
      struct stat info {};
      inspect_file_target(s.target, info);
    }
  }
  while (!staged_.empty()) {
    const Staged& s = staged_.front();
    if (s.directory)
      commit_directory(s.target, s.temporary);
    else if (std::rename(s.temporary.c_str(), s.target.c_str()) != 0)
      fail(s.target, "rename", errno);
    staged_.erase(staged_.begin());  // in place: nothing left to remove
  }
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  OutputSet outputs;
  outputs.stage_file(path, contents);
  outputs.commit();
}

void write_json_atomically(const std::string& path, const nlohmann::json& j) {
  OutputSet outputs;
  outputs.stage_json(path, j);
  outputs.commit();
}

}  // namespace trajgen
