// The cache of compiled runtimes (docs/architecture.md, "Runtime cache"): a
// directory only the caller can write, holding one entry per content hash;
// an entry's shared object is loaded only if its bytes match the SHA-256
// recorded when it was built.
#pragma once
#include <filesystem>
#include <string>

namespace trajgen {

inline constexpr const char* kRuntimeObject = "libtg_runtime.so";
inline constexpr const char* kRuntimeHashRecord = "libtg_runtime.so.sha256";

// $TRAJGEN_CACHE_DIR, else $XDG_CACHE_HOME/trajgen, else ~/.cache/trajgen,
// else $TMPDIR/trajgen-cache-<uid> (per user: a shared name could be
// pre-created by someone else).
std::filesystem::path runtime_cache_dir();

// Creates dir with mode 0700 if it is absent, then insists (by lstat) that it
// is a real directory, owned by the caller, that nobody else can write.
// Throws std::runtime_error naming dir and the reason. A directory the caller
// owns that others can only read (0755, as older trajgen made it) is
// tightened to 0700: nothing can have been planted in it.
void secure_cache_dir(const std::filesystem::path& dir);

// A file descriptor closed on destruction.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd();
  Fd(Fd&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  Fd& operator=(Fd&& o) noexcept;
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }

 private:
  int fd_;
};

// The entry's shared object, opened, if the entry is complete (hash record
// present) and the object's bytes hash to the record; else an invalid Fd and
// the reason in why ("absent" when there is no entry at all). Loading through
// this descriptor loads exactly the bytes that were checked.
Fd open_verified_entry(const std::filesystem::path& entry, std::string& why);

// Hashes the complete shared object in staging and writes its record
// (temp + rename, after the object, so a present record means a whole entry).
// Throws if there is no non-empty object to hash.
void seal_entry(const std::filesystem::path& staging);

// Removes .staging-* and .old-* folders of cache that are more than an hour
// old: left by a process that was killed while building.
void remove_stale_staging(const std::filesystem::path& cache);

// Renames the sealed staging folder to entry, first moving aside an invalid
// entry of that name. Returns false if another process installed a valid
// entry first (staging is then left for the caller to remove).
bool install_entry(const std::filesystem::path& staging, const std::filesystem::path& entry);

}  // namespace trajgen
