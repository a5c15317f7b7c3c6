// SimRip — the binary forms of world state, tick inputs and the world model, as stored.
// Little-endian, fixed layout, doubles as raw IEEE bits: decoding gives back the same bits.
#pragma once

#include <cstdint>
#include <expected>
#include <span>
#include <string>
#include <vector>

#include "world/tick_input.hpp"
#include "world/world_model.hpp"
#include "world/world_state.hpp"

namespace simrip {

using Bytes = std::vector<std::uint8_t>;

Bytes EncodeState(const WorldState& state);
std::expected<WorldState, std::string> DecodeState(std::span<const std::uint8_t> bytes);

Bytes EncodeInput(const TickInput& input);
std::expected<TickInput, std::string> DecodeInput(std::span<const std::uint8_t> bytes);

Bytes EncodeModel(const WorldModel& model);
std::expected<WorldModel, std::string> DecodeModel(std::span<const std::uint8_t> bytes);

}  // namespace simrip
