#include "spec/json_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>
#include <fmt/format.h>
#include "spec/json_reader.hpp"
#include "spec/spec.hpp"

namespace trajgen {
namespace {

using Json = nlohmann::json;

// Builds the DOM like nlohmann's own parser, but refuses a duplicate key with
// its full path. nlohmann's callback parser cannot be used for this: after
// every object it rescans the parent container for discarded values, which
// made a long obstacles array quadratic (300k obstacles: 55 s).
class StrictDomBuilder : public nlohmann::json_sax<Json> {
 public:
  explicit StrictDomBuilder(Json& root) : root_(root) {}
  const std::string& error() const { return error_; }

  bool null() override { return add(nullptr) != nullptr; }
  bool boolean(bool value) override { return add(value) != nullptr; }
  bool number_integer(number_integer_t value) override { return add(value) != nullptr; }
  bool number_unsigned(number_unsigned_t value) override { return add(value) != nullptr; }
  bool number_float(number_float_t value, const string_t&) override { return add(value) != nullptr; }
  bool string(string_t& value) override { return add(std::move(value)) != nullptr; }
  bool binary(binary_t& value) override { return add(Json::binary(std::move(value))) != nullptr; }
  bool start_object(std::size_t) override { return open(Json::object()); }
  bool start_array(std::size_t) override { return open(Json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& key) override {
    Frame& frame = open_.back();
    // The object itself is the set of keys seen so far: O(log n) per key.
    if (frame.value->contains(key)) {
      error_ = fmt::format("{}: duplicate key \"{}\"", path_to(key), printable_key(key));
      return false;
    }
    frame.key = std::move(key);
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    error_ = fmt::format("not valid JSON ({})", e.what());
    return false;
  }

 private:
  struct Frame {
    Json* value;      // an open object or array
    std::string key;  // objects: the key of the member being read
  };

  // Stores value where the parser is and returns where it went. Pointers
  // into a parent array stay valid: it grows only after its child closed.
  Json* add(Json value) {
    if (open_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Frame& frame = open_.back();
    if (frame.value->is_array()) {
      frame.value->push_back(std::move(value));
      return &frame.value->back();
    }
    return &((*frame.value)[frame.key] = std::move(value));
  }
  bool open(Json value) {
    // Deeper nesting than any input needs would only feed recursive code
    // (copies, dumps) with a stack overflow.
    if (open_.size() >= kMaxJsonDepth) {
      error_ = fmt::format("{}: nested more than {} levels deep", path_to(std::string()), kMaxJsonDepth);
      return false;
    }
    Json* where = add(std::move(value));
    open_.push_back({where, {}});
    return true;
  }
  bool close() {
    open_.pop_back();
    return true;
  }
  // The path of key in the innermost open object (of that object when key
  // is empty), from the root.
  std::string path_to(const std::string& key) const {
    std::string path;
    for (std::size_t k = 0; k + 1 < open_.size(); ++k)
      path = open_[k].value->is_array() ? element_path(path, open_[k].value->size() - 1)
                                         : field_path(path, open_[k].key);
    if (!key.empty()) path = field_path(path, key);
    return path.empty() ? "(top level)" : path;
  }

  Json& root_;
  std::vector<Frame> open_;
  std::string error_;
};

[[noreturn]] void fail_to_read(const std::string& path, const std::string& what, int error_number) {
  throw InputError(fmt::format("{}: {} ({})", path, what, std::strerror(error_number)));
}

// Closes the descriptor on every way out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::string too_big(const std::string& path, const std::string& size) {
  return fmt::format("{}: {} bytes, more than the input limit of {} bytes ({} MiB)", path, size,
                     kMaxJsonFileBytes, kMaxJsonFileBytes >> 20);
}

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& origin) {
  Json j;
  StrictDomBuilder builder(j);
  bool ok = false;
  try {
    ok = Json::sax_parse(text, &builder);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(origin + ": not valid JSON (" + e.what() + ")");
  }
  if (!ok) throw InputError(origin + ": " + builder.error());
  return j;
}

nlohmann::json read_json_file(const std::string& path) {
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) throw InputError(path + ": cannot open file");
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) fail_to_read(path, "cannot read file", errno);
  if (S_ISDIR(info.st_mode)) throw InputError(path + ": is a directory, not a JSON file");
  // Refused before reading: a huge file would cost memory and minutes.
  if (S_ISREG(info.st_mode) && static_cast<unsigned long long>(info.st_size) > kMaxJsonFileBytes)
    throw InputError(too_big(path, std::to_string(info.st_size)));
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = ::read(file.fd, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) fail_to_read(path, "cannot read file", errno);
    if (got == 0) break;
    text.append(buffer, static_cast<std::size_t>(got));
    // A pipe has no size up front; stop as soon as it is too long.
    if (text.size() > kMaxJsonFileBytes) throw InputError(too_big(path, "over " + std::to_string(kMaxJsonFileBytes)));
  }
  return parse_json_text(text, path);
}

}  // namespace trajgen
