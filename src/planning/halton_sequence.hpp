#pragma once
// A Halton sequence in [0,1)^dims: coordinate k is the radical inverse of the index in the k-th
// prime base. Rotated by a random offset per coordinate (Cranley-Patterson), drawn from the
// seed: the points stay evenly spread, and different seeds give different sequences.
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

namespace armada::rrt {

class HaltonSequence {
 public:
  HaltonSequence(int dims, std::uint64_t seed) : bases_(primes(dims)), offsets_(dims) {
    std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
    for (double& o : offsets_) o = std::uniform_real_distribution<double>(0, 1)(rng);
  }

  // The next point; `out` gets dims values.
  void next(double* out) {
    ++index_;  // index 0 is the origin in every base: skipped
    for (std::size_t k = 0; k < bases_.size(); ++k) {
      double u = radical_inverse(index_, bases_[k]) + offsets_[k];
      out[k] = u >= 1 ? u - 1 : u;
    }
  }

 private:
  static double radical_inverse(std::uint64_t i, unsigned base) {
    double value = 0, scale = 1.0 / base;
    for (; i > 0; i /= base, scale /= base) value += static_cast<double>(i % base) * scale;
    return value;
  }
  static std::vector<unsigned> primes(int count) {
    if (count < 0 || count > 4096) throw std::invalid_argument("Halton: 0..4096 dimensions");
    std::vector<unsigned> out;
    for (unsigned n = 2; static_cast<int>(out.size()) < count; ++n) {
      bool prime = true;
      for (unsigned p : out) {
        if (p * p > n) break;
        if (n % p == 0) {
          prime = false;
          break;
        }
      }
      if (prime) out.push_back(n);
    }
    return out;
  }

  std::vector<unsigned> bases_;
  std::vector<double> offsets_;
  std::uint64_t index_ = 0;
};

}  // namespace armada::rrt
