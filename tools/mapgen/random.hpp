// Portable, seeded randomness for offroad-mapgen: std::mt19937_64 is specified bit-exactly by
// the standard, the distributions are not, so uniform/normal are implemented here. Noise is a
// hash-based 2D gradient noise, so every pixel can be evaluated independently (and in any order).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "geometry.hpp"

namespace offroad::mapgen {

inline uint64_t mix64(uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Derives an independent seed for a sub-generator (so that one stage does not shift the others).
inline uint64_t derive_seed(uint64_t seed, uint64_t stream) { return mix64(mix64(seed) ^ mix64(stream * 0x632BE59BD9B4E019ull)); }

class Rng {
 public:
  explicit Rng(uint64_t seed) : eng_(seed) {}
  uint64_t next() { return eng_(); }
  // [0, 1) with 53 random bits
  double uniform() { return static_cast<double>(eng_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  // integer in [lo, hi]
  int uniform_int(int lo, int hi) {
    if (hi <= lo) return lo;
    return lo + static_cast<int>(eng_() % static_cast<uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return uniform() < p; }
  double normal(double mean = 0.0, double sd = 1.0) {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }
  double normal_clamped(double mean, double sd, double lim) {
    const double v = normal(0.0, sd);
    return mean + std::clamp(v, -lim, lim);
  }
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (size_t i = v.size(); i > 1; --i) {
      const size_t j = static_cast<size_t>(eng_() % i);
      std::swap(v[i - 1], v[j]);
    }
  }

 private:
  std::mt19937_64 eng_;
};

// 2D gradient noise (Perlin style, hashed lattice), output roughly in [-1, 1].
class GradientNoise {
 public:
  explicit GradientNoise(uint64_t seed = 0) : seed_(mix64(seed)) {}

  double operator()(double x, double y) const {
    const double fx = std::floor(x), fy = std::floor(y);
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    const double dx = x - fx, dy = y - fy;
    const double n00 = corner(ix, iy, dx, dy);
    const double n10 = corner(ix + 1, iy, dx - 1.0, dy);
    const double n01 = corner(ix, iy + 1, dx, dy - 1.0);
    const double n11 = corner(ix + 1, iy + 1, dx - 1.0, dy - 1.0);
    const double u = fade(dx), v = fade(dy);
    const double a = n00 + (n10 - n00) * u;
    const double b = n01 + (n11 - n01) * u;
    return 1.41421356 * (a + (b - a) * v);
  }

  // Fractal sum; x, y already divided by the base wavelength.
  double fbm(double x, double y, int octaves, double gain = 0.5) const {
    double sum = 0.0, amp = 1.0, norm = 0.0;
    for (int o = 0; o < octaves; ++o) {
      // shift and rotate each octave a little to hide lattice alignment
      const double rx = x * 0.8 - y * 0.6 + 19.1 * o;
      const double ry = x * 0.6 + y * 0.8 + 7.3 * o;
      sum += amp * (*this)(rx, ry);
      norm += amp;
      amp *= gain;
      x *= 2.03;
      y *= 2.03;
    }
    return sum / norm;
  }

 private:
  static double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
  double corner(int ix, int iy, double dx, double dy) const {
    const uint64_t h = mix64(seed_ ^ (static_cast<uint64_t>(static_cast<uint32_t>(ix)) * 0x9E3779B97F4A7C15ull) ^
                             (static_cast<uint64_t>(static_cast<uint32_t>(iy)) * 0xC2B2AE3D27D4EB4Full));
    static constexpr double kGx[16] = {1.0,      0.92388,  0.707107, 0.382683, 0.0,       -0.382683,
                                       -0.707107, -0.92388, -1.0,     -0.92388, -0.707107, -0.382683,
                                       0.0,      0.382683, 0.707107, 0.92388};
    static constexpr double kGy[16] = {0.0,      0.382683,  0.707107, 0.92388,   1.0,       0.92388,
                                       0.707107, 0.382683,  0.0,      -0.382683, -0.707107, -0.92388,
                                       -1.0,     -0.92388, -0.707107, -0.382683};
    const int g = static_cast<int>(h >> 60);
    return kGx[g] * dx + kGy[g] * dy;
  }
  uint64_t seed_;
};

// Per-pixel white noise in [-1, 1).
inline double hash_noise(int64_t x, int64_t y, uint64_t seed) {
  const uint64_t h = mix64(seed ^ (static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ull) ^
                           (static_cast<uint64_t>(y) * 0xD6E8FEB86659FD93ull));
  return static_cast<double>(h >> 11) * 0x1.0p-52 - 1.0;
}

}  // namespace offroad::mapgen
