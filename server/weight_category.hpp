// SimRip — "heavy" grounded as a range of the weighing procedure's reading, as the paper grounds
// it (docs/ARCHITECTURE.md, section 1).
#pragma once

#include <string_view>

namespace simrip {

//! kg at and above which a weighed object is "heavy". Between the weigh scenario's 0.1 kg and
//! 0.2 kg blocks, and above every token of the crowd (0.02–0.09 kg): what a child's hand
//! would call heavy among these; weigh's spread (≈0.01 kg) keeps readings clear of it.
inline constexpr double kHeavyKg = 0.15;

//! "heavy" or "light".
inline std::string_view WeightCategory(double kg) { return kg >= kHeavyKg ? "heavy" : "light"; }

}  // namespace simrip
