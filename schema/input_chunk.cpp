// SimRip — the byte layout of one input_chunks row: consecutive ticks' inputs, length-prefixed.
#include "schema/input_chunk.hpp"

namespace simrip {

void AppendRecord(std::vector<std::uint8_t>& records, std::span<const std::uint8_t> input) {
  std::uint64_t length = input.size();
  do {
    const auto low = static_cast<std::uint8_t>(length & 0x7f);
    length >>= 7;
    records.push_back(length != 0 ? (low | 0x80) : low);
  } while (length != 0);
  records.insert(records.end(), input.begin(), input.end());
}

std::optional<std::vector<std::span<const std::uint8_t>>> SplitRecords(
    std::span<const std::uint8_t> records, std::int64_t count) {
  std::vector<std::span<const std::uint8_t>> out;
  if (count < 0 || static_cast<std::uint64_t>(count) > records.size()) return std::nullopt;
  out.reserve(static_cast<std::size_t>(count));
  std::size_t pos = 0;
  while (pos < records.size()) {
    std::uint64_t length = 0;
    for (int shift = 0;; shift += 7) {
      // A length never needs more than 64 bits (ten LEB128 bytes).
      if (pos == records.size() || shift > 63) return std::nullopt;
      const std::uint8_t byte = records[pos++];
      length |= static_cast<std::uint64_t>(byte & 0x7f) << shift;
      if ((byte & 0x80) == 0) break;
    }
    if (length > records.size() - pos) return std::nullopt;
    out.push_back(records.subspan(pos, static_cast<std::size_t>(length)));
    pos += static_cast<std::size_t>(length);
  }
  if (out.size() != static_cast<std::size_t>(count)) return std::nullopt;
  return out;
}

}  // namespace simrip
