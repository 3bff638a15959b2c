#include "spec/random_stream.hpp"

#include <cmath>

namespace trajgen {

std::uint64_t splitmix64_next(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

namespace {
std::uint64_t rotate_left(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

RandomStream::RandomStream(std::uint64_t seed) {
  // splitmix64 never yields four zero words, which xoshiro must avoid.
  for (auto& word : s_) word = splitmix64_next(seed);
}

RandomStream RandomStream::from_state(const std::array<std::uint64_t, 4>& state) {
  RandomStream r;
  for (int k = 0; k < 4; ++k) r.s_[k] = state[static_cast<std::size_t>(k)];
  return r;
}

std::uint64_t RandomStream::next() {
  const std::uint64_t result = rotate_left(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotate_left(s_[3], 45);
  return result;
}

double RandomStream::unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double RandomStream::uniform(double lo, double hi) {
  // An explicit fma: an implicit a + b * c may or may not be contracted
  // depending on the compiler and target, which would change the bits.
  return std::fma(hi - lo, unit(), lo);
}

int RandomStream::uniform_int(int lo, int hi) {
  const std::uint64_t span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
  // Largest multiple of span that fits: draws at or above it are redrawn.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
  std::uint64_t x = next();
  while (x >= limit) x = next();
  return static_cast<int>(lo + static_cast<std::int64_t>(x % span));
}

}  // namespace trajgen
