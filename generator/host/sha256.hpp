// SHA-256 (FIPS 180-4), to check that a cached shared object is the one that
// was built before it is loaded.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace trajgen {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, size_t bytes);
  std::array<uint8_t, 32> finish();  // once; the object is spent afterwards

 private:
  void block(const uint8_t* p);
  std::array<uint32_t, 8> h_;
  uint8_t buffer_[64] = {};
  size_t buffered_ = 0;
  uint64_t total_ = 0;  // bytes
};

// Lower-case hex digest of bytes.
std::string sha256_hex(const std::string& bytes);
std::string to_hex(const std::array<uint8_t, 32>& digest);

}  // namespace trajgen
