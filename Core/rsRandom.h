/**
 * @file rsRandom.h
 * @brief The host's random numbers for ray launching (splitmix64, pure C++).
 */
#ifndef rsRandom_h
#define rsRandom_h

#include <cstdint>

namespace rs
{

/** splitmix64: small, portable, deterministic; one stream per seed. */
struct Random
{
  std::uint64_t state;
  explicit Random(std::uint64_t seed)
    : state(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull)
  {
  }
  /** Uniform in [0, 1), 53 bits. */
  double uniform()
  {
    std::uint64_t z = (this->state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
  }
};

}

#endif
