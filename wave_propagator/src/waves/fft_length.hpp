// FFT lengths with small prime factors (private to the waves library).
// Eigen's FFT (kissfft) has radix butterflies for 2, 3, 4 and 5 and a generic
// O(p) butterfly for any other prime factor p: a record of prime length 10^5
// would cost O(N^2). Records are padded (signals) or cut (analysis windows) to
// a length whose prime factors are at most 7.
#pragma once

#include <cstddef>

namespace hycoast::waves {

inline bool has_small_factors(std::size_t n) {
  if (n == 0) return false;
  for (std::size_t p : {2u, 3u, 5u, 7u}) {
    while (n % p == 0) n /= p;
  }
  return n == 1;
}

// The smallest length >= n with prime factors <= 7.
inline std::size_t fft_length_at_least(std::size_t n) {
  while (!has_small_factors(n)) ++n;
  return n;
}

// The largest length <= n with prime factors <= 7 (n >= 1); at most a few
// percent shorter for long records.
inline std::size_t fft_length_at_most(std::size_t n) {
  while (n > 1 && !has_small_factors(n)) --n;
  return n;
}

}  // namespace hycoast::waves
