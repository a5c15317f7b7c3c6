// SimRip — rebuilding any tick of a stored episode: the keyframe at or before it, then the
// logged inputs re-simulated in a private world (Drake's Context::Clone: never the live one).
#pragma once

#include <memory>
#include <optional>

#include "schema/episode_store.hpp"
#include "world/world.hpp"

namespace simrip {

//! One reader and one private world, used by one thread at a time. Keeps its world where the
//! last request left it, so requests walking forward in time step on instead of restoring.
class StateReconstructor {
 public:
  StateReconstructor(std::unique_ptr<EpisodeReader> reader, const WorldModel& model);

  EpisodeReader& reader() { return *reader_; }
  //! The state at `tick`, which must be committed. Throws StoreFailure if the file fails.
  WorldState StateAt(Tick tick);

 private:
  std::unique_ptr<EpisodeReader> reader_;
  World world_;
  std::optional<Tick> world_tick_;  //!< set while world_ holds a replayed tick
};

}  // namespace simrip
