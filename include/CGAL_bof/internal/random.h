// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INTERNAL_RANDOM_H
#define CGAL_BOF_INTERNAL_RANDOM_H

// The one pseudo-random generator of CGAL_bof: splitmix64 seeding + xoshiro256** (Blackman &
// Vigna), with uniform, integer, sign and normal draws written out here, so that every random
// choice of the library is the same on every platform and standard library for a given seed
// (std::*_distribution are implementation-defined). Doubles are (x >> 11) * 2^-53.

#include <cmath>
#include <cstdint>
#include <initializer_list>

namespace CGAL_bof {
namespace internal {

class Random
{
public:
  explicit Random(std::uint64_t seed = 0)
  {
    std::uint64_t x = seed;
    for(std::uint64_t& s : m_s) s = splitmix64(x);
  }

  std::uint64_t next()
  {
    const std::uint64_t result = rotl(m_s[1] * 5, 7) * 9;
    const std::uint64_t t = m_s[1] << 17;
    m_s[2] ^= m_s[0];
    m_s[3] ^= m_s[1];
    m_s[1] ^= m_s[2];
    m_s[0] ^= m_s[3];
    m_s[2] ^= t;
    m_s[3] = rotl(m_s[3], 45);
    return result;
  }

  // Uniform in [0, 1).
  double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }
  // Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  // Uniform integer in [0, n).
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : next() % n; }
  // +1 or -1 with probability 1/2 (the top bit).
  double sign() { return (next() >> 63) ? 1.0 : -1.0; }
  // Standard normal (Marsaglia's polar method; the second value of each pair is kept for the
  // next call), fully specified, unlike std::normal_distribution.
  double normal()
  {
    if(m_has_spare)
    {
      m_has_spare = false;
      return m_spare;
    }
    double u, v, s;
    do
    {
      u = 2 * uniform() - 1;
      v = 2 * uniform() - 1;
      s = u * u + v * v;
    } while(s >= 1 || s == 0);
    const double f = std::sqrt(-2 * std::log(s) / s);
    m_spare = v * f;
    m_has_spare = true;
    return u * f;
  }
  // Normal with mean m and standard deviation sd.
  double normal(double m, double sd) { return m + sd * normal(); }

  // A seed derived from (seed, stream): independent streams for restarts, threads, models.
  static std::uint64_t derive(std::uint64_t seed, std::uint64_t stream)
  {
    std::uint64_t x = seed ^ (0x9E3779B97F4A7C15ULL * (stream + 1));
    return splitmix64(x);
  }

  // A seed that hashes several words (splitmix64 chained from a fixed constant), for streams
  // named by a tuple such as (seed, purpose, class, model).
  static std::uint64_t hash(std::initializer_list<std::uint64_t> words)
  {
    std::uint64_t h = 0x243F6A8885A308D3ULL;
    for(std::uint64_t w : words)
    {
      h ^= w;
      h = splitmix64(h);
    }
    return h;
  }

private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix64(std::uint64_t& x)
  {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint64_t m_s[4];
  double m_spare = 0;
  bool m_has_spare = false;
};

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_INTERNAL_RANDOM_H
