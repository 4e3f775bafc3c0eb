#pragma once
// splitmix64 (Steele, Lea & Flood 2014): a tiny generator whose stream is the same on every
// platform and standard library, so a seeded scene is reproducible everywhere.
#include <cstdint>

namespace bsph {

struct SplitMix64 {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double symmetric() { return 2.0 * unit() - 1.0; }                       // [-1, 1)
};

}  // namespace bsph
