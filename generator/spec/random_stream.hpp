// A portable random stream: xoshiro256** seeded through splitmix64, and
// uniform draws made of exactly specified IEEE operations, so a seed gives
// the same numbers on every compiler and platform (std:: distributions do not).
#pragma once
#include <array>
#include <cstdint>

namespace trajgen {

// One step of splitmix64 (Steele, Lea, Flood 2014): advances state, returns output.
std::uint64_t splitmix64_next(std::uint64_t& state);

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed);
  // Raw state, for checking against the reference test vectors.
  static RandomStream from_state(const std::array<std::uint64_t, 4>& state);
  std::uint64_t next();                 // xoshiro256** (Blackman, Vigna 2018)
  double unit();                        // k * 2^-53, k uniform in 0 .. 2^53 - 1
  double uniform(double lo, double hi); // fma(hi - lo, unit(), lo): one rounding everywhere
  int uniform_int(int lo, int hi);      // lo .. hi inclusive, unbiased (rejection)

 private:
  RandomStream() = default;
  std::uint64_t s_[4] = {};
};

}  // namespace trajgen
