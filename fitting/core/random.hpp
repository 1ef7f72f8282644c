// Seeded random draws that give the same numbers under every standard library: the engine is
// std::mt19937_64 (its sequence is fixed by the standard), the distributions are our own.
#pragma once

#include <cstdint>
#include <random>

namespace chaserig {

// std::uniform_*_distribution and std::normal_distribution are implementation-defined, so a
// recorded seed drawn through them gives other data under libc++ than under libstdc++. Every
// seeded draw that is recorded, or that a test's expectation depends on, goes through Rng.
// The draw order is part of the contract: each call consumes a documented number of engine words.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  // The next raw 64-bit engine word.
  std::uint64_t next() { return engine_(); }

  // Uniform in [a, b): the top 53 bits of one engine word as (x >> 11) * 2^-53, a double in
  // [0, 1) with every value equally likely, then a + (b - a) * u. One engine word.
  double uniform(double a, double b);

  // Uniform integer in [lo, hi] (lo <= hi), unbiased by rejection: a word x below 2^64 mod n
  // (n = hi - lo + 1) is redrawn, so the accepted words cover each residue of n equally often;
  // the result is lo + x mod n. At least one engine word (almost always exactly one).
  std::int64_t uniform_int(std::int64_t lo, std::int64_t hi);

  // Normal with the given mean and standard deviation (sd >= 0), by Marsaglia's polar method:
  // draw u, v uniform in [-1, 1) until 0 < s = u^2 + v^2 < 1, then u * f and v * f with
  // f = sqrt(-2 ln(s) / s) are two independent standard normals. The first is returned and the
  // second cached for the next call, so draws come in pairs from the same engine words. Only
  // std::log (glibc's, the same for gcc and clang builds) and the correctly rounded std::sqrt
  // are used, so the values are bit-identical across compilers on one C library.
  double normal(double mean, double sd);

  // True with probability p: uniform(0, 1) < p (p <= 0 never, p >= 1 always). One engine word.
  bool chance(double p) { return uniform(0.0, 1.0) < p; }

 private:
  std::mt19937_64 engine_;
  double cached_normal_ = 0.0;
  bool has_cached_normal_ = false;
};

}  // namespace chaserig
