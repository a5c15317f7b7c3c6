// SimRip — ground truth written beside an episode: where every object, the arm and the user
// really were, and what the robot or the user's hand touched, for tests and accuracy
// measurements only. Its own SQLite file, so nothing that reads episodes (world/, sensing/,
// query/) ever opens it by accident.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "plant/plant.hpp"

namespace simrip {

//! The truth file that goes with an episode file: "table.db" -> "table.truth.db".
std::filesystem::path TruthPathFor(const std::filesystem::path& episode);

//! The scene JSON a truth file keeps; nullopt when `path` is missing, is not a truth file or
//! keeps no scene (one written before the scene moved here).
std::optional<std::string> SceneInTruth(const std::filesystem::path& path);

class TruthLog {
 public:
  //! Creates `path` (which must not exist; throws std::runtime_error naming the file otherwise).
  explicit TruthLog(const std::filesystem::path& path);
  ~TruthLog();  //!< commits what was written

  //! The tabletop as scene-file JSON (names, masses, positions: what the robot must not read),
  //! once, before the first state.
  void WriteScene(const std::string& scene_json);
  //! The true objects, once, after the scene is laid out.
  void WriteObjects(const Plant& plant);
  //! The true state at an episode tick (the mental model's 10 ms ticks), and every tick since
  //! the previous call in which the robot or the user's hand touched an object (the plant's
  //! contact spells). Contacts before the first call are not written.
  void WriteState(const Plant& plant, std::int64_t episode_tick);
  //! Makes everything written so far durable.
  void Commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace simrip
