// SimRip — the scenarios' random numbers: mt19937_64 is specified bit for bit by the C++
// standard, while the <random> distributions are not, so the mapping to doubles is ours.
#pragma once

#include <cstdint>
#include <random>

namespace simrip {

class ScenarioRandom {
 public:
  explicit ScenarioRandom(std::uint64_t seed) : engine_(seed) {}
  double Uniform(double low, double high) {
    const double unit = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return low + (high - low) * unit;
  }
  std::uint64_t Below(std::uint64_t bound) { return engine_() % bound; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace simrip
