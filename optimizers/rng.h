#ifndef WALKOPT_OPTIMIZERS_RNG_H_
#define WALKOPT_OPTIMIZERS_RNG_H_

#include <cstdint>
#include <random>
#include <string>

namespace walkopt {

// Portable, serialisable random source. std::*_distribution results differ between standard
// libraries and carry hidden state, so the draws are computed here from raw 64-bit outputs.
class Rng {
 public:
  explicit Rng(uint64_t seed = 0) : engine_(seed) {}

  uint64_t NextU64() { return engine_(); }
  double Uniform();                            // [0, 1)
  double Uniform(double lo, double hi);        // [lo, hi)
  int64_t UniformInt(int64_t lo, int64_t hi);  // [lo, hi]
  double Normal();                             // standard normal, Box-Muller, no cached value
  double Normal(double mean, double stddev) { return mean + stddev * Normal(); }

  std::string Save() const;
  void Load(const std::string& text);

 private:
  std::mt19937_64 engine_;
};

// Derives an independent seed from a base seed and a stream index (SplitMix64 mixing), so
// evaluation i of a study always gets the same seed whatever thread runs it.
uint64_t DeriveSeed(uint64_t base, uint64_t index);

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_RNG_H_
