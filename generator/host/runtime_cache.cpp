#include "host/runtime_cache.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "host/sha256.hpp"

namespace trajgen {

namespace fs = std::filesystem;

Fd::~Fd() {
  if (fd_ >= 0) ::close(fd_);
}

Fd& Fd::operator=(Fd&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

namespace {

std::string octal(mode_t mode) { return fmt::format("{:04o}", mode & 07777); }

// Why a file or folder of the cache must not be trusted, or "" if it may be.
std::string ownership_problem(const struct stat& st) {
  if (st.st_uid != ::geteuid())
    return fmt::format("owned by uid {}, not you (uid {})", st.st_uid, ::geteuid());
  if (st.st_mode & (S_IWGRP | S_IWOTH))
    return fmt::format("mode {} lets others write; must be 0700", octal(st.st_mode));
  return "";
}

std::string hash_of(int fd, off_t& bytes) {
  Sha256 h;
  char buf[1 << 16];
  bytes = 0;
  for (;;) {
    const ssize_t got = ::read(fd, buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return "";
    if (got == 0) break;
    h.update(buf, size_t(got));
    bytes += got;
  }
  return to_hex(h.finish());
}

// The 64 hex digits of a hash record, or "" if it is not one.
std::string read_record(const fs::path& path, std::string& why) {
  Fd fd(::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC));
  struct stat st;
  if (!fd.valid() || ::fstat(fd.get(), &st) != 0) {
    why = fmt::format("no hash record ({})", std::strerror(errno));
    return "";
  }
  why = S_ISREG(st.st_mode) ? ownership_problem(st) : "is not a regular file";
  if (!why.empty()) {
    why = "hash record " + why;
    return "";
  }
  char buf[80];
  const ssize_t got = ::read(fd.get(), buf, sizeof buf);
  std::string text(buf, got > 0 ? size_t(got) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  if (text.size() != 64 || text.find_first_not_of("0123456789abcdef") != std::string::npos) {
    why = "hash record is malformed";
    return "";
  }
  return text;
}

void write_all(int fd, const std::string& bytes, const fs::path& path) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t put = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (put < 0 && errno == EINTR) continue;
    if (put < 0) throw std::runtime_error(fmt::format("{}: cannot write: {}", path.string(), std::strerror(errno)));
    done += size_t(put);
  }
}

}  // namespace

fs::path runtime_cache_dir() {
  if (const char* d = std::getenv("TRAJGEN_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return fs::path(d) / "trajgen";
  if (const char* d = std::getenv("HOME"); d && *d) return fs::path(d) / ".cache" / "trajgen";
  return fs::temp_directory_path() / fmt::format("trajgen-cache-{}", ::geteuid());
}

void secure_cache_dir(const fs::path& dir) {
  const auto refuse = [&](const std::string& why) {
    return std::runtime_error(fmt::format("runtime cache directory {}: {}", dir.string(), why));
  };
  struct stat st;
  // Only an absent cache is created: a read-only one must see no writes.
  if (::lstat(dir.c_str(), &st) != 0 && errno == ENOENT) {
    std::error_code ec;
    if (dir.has_parent_path()) fs::create_directories(dir.parent_path(), ec);
    if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST)
      throw refuse(fmt::format("cannot create it: {}", std::strerror(errno)));
  }
  if (::lstat(dir.c_str(), &st) != 0) throw refuse(std::strerror(errno));
  // A link could be re-pointed at a folder someone else controls.
  if (S_ISLNK(st.st_mode)) throw refuse("is a symbolic link; must be a real directory");
  if (!S_ISDIR(st.st_mode)) throw refuse("is not a directory");
  if (const std::string why = ownership_problem(st); !why.empty())
    throw refuse(why + " (its entries could have been planted by someone else)");
  if ((st.st_mode & 077) == 0) return;
  // Others may read but not write: tighten it through a descriptor of the
  // very directory checked above.
  Fd fd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
  struct stat again;
  const bool same = fd.valid() && ::fstat(fd.get(), &again) == 0 && again.st_ino == st.st_ino &&
                    again.st_dev == st.st_dev;
  if (same && ::fchmod(fd.get(), st.st_mode & 0700) == 0) return;
  if (same && errno == EROFS) return;  // nobody can write a read-only file system either
  throw refuse(fmt::format("mode {} lets others read it and it cannot be made 0700: {}",
                             octal(st.st_mode), std::strerror(errno)));
}

Fd open_verified_entry(const fs::path& entry, std::string& why) {
  struct stat st;
  if (::lstat(entry.c_str(), &st) != 0) {
    why = (errno == ENOENT) ? "absent" : std::strerror(errno);
    return Fd();
  }
  if (S_ISLNK(st.st_mode) || !S_ISDIR(st.st_mode)) {
    why = S_ISLNK(st.st_mode) ? "is a symbolic link" : "is not a directory";
    return Fd();
  }
  if (!(why = ownership_problem(st)).empty()) return Fd();
  const std::string recorded = read_record(entry / kRuntimeHashRecord, why);
  if (recorded.empty()) return Fd();
  Fd fd(::open((entry / kRuntimeObject).c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC));
  if (!fd.valid() || ::fstat(fd.get(), &st) != 0) {
    why = fmt::format("{}: {}", kRuntimeObject, std::strerror(errno));
    return Fd();
  }
  why = S_ISREG(st.st_mode) ? ownership_problem(st) : "is not a regular file";
  if (!why.empty()) {
    why = fmt::format("{} {}", kRuntimeObject, why);
    return Fd();
  }
  off_t bytes = 0;
  const std::string actual = hash_of(fd.get(), bytes);
  if (bytes == 0) {
    why = fmt::format("{} is empty", kRuntimeObject);
    return Fd();
  }
  if (actual != recorded) {
    why = fmt::format("{} does not match its recorded SHA-256 (truncated or changed)", kRuntimeObject);
    return Fd();
  }
  why.clear();
  return fd;
}

void seal_entry(const fs::path& staging) {
  const fs::path object = staging / kRuntimeObject;
  Fd fd(::open(object.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC));
  off_t bytes = 0;
  const std::string digest = fd.valid() ? hash_of(fd.get(), bytes) : "";
  if (bytes == 0) throw std::runtime_error(fmt::format("{}: missing or empty", object.string()));
  // The object reaches the disk before the record that vouches for it.
  ::fsync(fd.get());
  const fs::path record = staging / kRuntimeHashRecord;
  const fs::path tmp = staging / (std::string(kRuntimeHashRecord) + ".tmp");
  Fd out(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600));
  if (!out.valid())
    throw std::runtime_error(fmt::format("{}: cannot create: {}", tmp.string(), std::strerror(errno)));
  write_all(out.get(), digest + "\n", tmp);
  ::fsync(out.get());
  if (::rename(tmp.c_str(), record.c_str()) != 0)
    throw std::runtime_error(fmt::format("{}: cannot rename into place: {}", record.string(), std::strerror(errno)));
}

void remove_stale_staging(const fs::path& cache) {
  std::error_code ec;
  const auto now = fs::file_time_type::clock::now();
  for (fs::directory_iterator it(cache, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(".staging-", 0) != 0 && name.rfind(".old-", 0) != 0) continue;
    std::error_code stat_ec;
    const auto when = fs::symlink_status(it->path(), stat_ec).type() == fs::file_type::directory
                          ? fs::last_write_time(it->path(), stat_ec)
                          : now;
    // A younger one may belong to a build running right now.
    if (!stat_ec && now - when > std::chrono::hours(1)) fs::remove_all(it->path(), stat_ec);
  }
}

bool install_entry(const fs::path& staging, const fs::path& entry) {
  struct stat st;
  fs::path aside;
  std::string why;
  if (open_verified_entry(entry, why).valid()) return false;  // repaired meanwhile: keep that one
  if (::lstat(entry.c_str(), &st) == 0) {
    // An invalid entry (or a link) is moved out of the way whole; a folder
    // rename cannot replace a non-empty one.
    std::string pattern = (entry.parent_path() / ".old-XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw std::runtime_error(fmt::format("{}: cannot make room: {}", entry.string(), std::strerror(errno)));
    aside = pattern;
    if (::rename(entry.c_str(), (aside / "entry").c_str()) != 0 && errno != ENOENT)
      throw std::runtime_error(fmt::format("{}: cannot move the invalid entry aside: {}", entry.string(), std::strerror(errno)));
  }
  const bool installed = ::rename(staging.c_str(), entry.c_str()) == 0;
  const int err = errno;
  if (!aside.empty()) {
    std::error_code ec;
    fs::remove_all(aside, ec);
  }
  if (installed) return true;
  if (err == EEXIST || err == ENOTEMPTY) return false;  // another process was quicker
  throw std::runtime_error(fmt::format("{}: cannot install: {}", entry.string(), std::strerror(err)));
}

}  // namespace trajgen
