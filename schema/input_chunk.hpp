// SimRip — the byte layout of one input_chunks row: consecutive ticks' inputs, length-prefixed.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace simrip {

//! Ticks per input_chunks row. A row per tick would spend more on row overhead than on inputs.
inline constexpr std::int64_t kInputChunkTicks = 100;

//! Appends one record to `records`: the input's length as unsigned LEB128, then its bytes.
void AppendRecord(std::vector<std::uint8_t>& records, std::span<const std::uint8_t> input);

//! The records of a chunk, in tick order, viewing `records`; nothing unless they parse into
//! exactly `count` records that use up every byte.
std::optional<std::vector<std::span<const std::uint8_t>>> SplitRecords(
    std::span<const std::uint8_t> records, std::int64_t count);

}  // namespace simrip
