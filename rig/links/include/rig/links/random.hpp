#pragma once
// The link model's random numbers: xoshiro256** seeded through splitmix64,
// written out here rather than taken from <random> because the standard
// distributions are not specified bit for bit, and the same scenario and seed
// must give the same bytes with any standard library.
#include <cstdint>

namespace rig::links {

// A seed for an independent stream: the same (seed, stream) always gives the
// same value, different streams give unrelated ones.
uint64_t derive_seed(uint64_t seed, uint64_t stream);

class Random {
 public:
  explicit Random(uint64_t seed);

  uint64_t next_u64();
  double uniform01();            // [0, 1), 53 random bits
  bool chance(double p);         // true with probability p (p <= 0 never, p >= 1 always)
  uint64_t below(uint64_t n);    // [0, n), n > 0, without modulo bias
  double exponential(double mean);

 private:
  uint64_t s_[4];
};

}  // namespace rig::links
