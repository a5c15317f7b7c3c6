#include "query/state_reconstructor.hpp"

#include "world/codec.hpp"

namespace simrip {
namespace {

template <typename T>
T OrFail(std::expected<T, std::string> decoded) {
  if (!decoded) throw StoreFailure("the episode holds a damaged record: " + decoded.error());
  return std::move(*decoded);
}

}  // namespace

StateReconstructor::StateReconstructor(std::unique_ptr<EpisodeReader> reader, const WorldModel& model)
    : reader_(std::move(reader)), world_(model) {}

WorldState StateReconstructor::StateAt(Tick tick) {
  auto keyframe = reader_->KeyframeAtOrBefore(tick);
  if (!keyframe) throw StoreFailure("the episode has no keyframe at or before tick " + std::to_string(tick));
  const Tick key_tick = keyframe->first;
  if (key_tick == tick) return OrFail(DecodeState(keyframe->second));

  const bool can_step_on = world_tick_ && *world_tick_ >= key_tick && *world_tick_ <= tick;
  if (!can_step_on) {
    world_tick_.reset();
    world_.Restore(OrFail(DecodeState(keyframe->second)));
    world_tick_ = key_tick;
  }
  const std::vector<Bytes> inputs = reader_->Inputs(*world_tick_ + 1, tick);
  if (static_cast<Tick>(inputs.size()) != tick - *world_tick_) {
    throw StoreFailure("the episode's input log has a gap before tick " + std::to_string(tick));
  }
  std::vector<Event> ignored;
  for (const Bytes& input : inputs) {
    world_tick_.reset();  // if decoding throws, the world is half-way and must be restored
    world_.Step(OrFail(DecodeInput(input)), ignored);
    world_tick_ = world_.tick();
  }
  return world_.Save();
}

}  // namespace simrip
