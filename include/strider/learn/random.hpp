#pragma once
// Portable random numbers for the optimizers. std::mt19937_64 is specified bit for bit by the
// standard; the std:: distributions are not (libstdc++ and libc++ differ), so the few
// distributions the optimizers need are implemented here on top of the raw engine.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace strider::learn {

using Engine = std::mt19937_64;

// Uniform in [0, 1): the top 53 bits of one engine draw.
inline double uniform01(Engine& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }

inline double uniform(Engine& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

// Uniform integer in [0, n), n > 0 (rejection sampling, no modulo bias).
inline std::uint64_t uniform_index(Engine& rng, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t r = rng();
  while (r >= limit) r = rng();
  return r % n;
}

// Standard normal by Box-Muller; uses two draws and keeps no cached value, so the engine is the
// whole state (checkpoints store only the engine).
inline double standard_normal(Engine& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// SplitMix64 finaliser: derives independent seeds (per evaluation, per repeat) from a run seed.
inline std::uint64_t mix_seed(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

inline std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return mix_seed(mix_seed(mix_seed(seed ^ mix_seed(a)) ^ mix_seed(b + 1)) ^ mix_seed(c + 2));
}

}  // namespace strider::learn
