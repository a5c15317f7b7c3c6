// SimRip — the plain records an episode file holds, as the store reads and writes them.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "world/event.hpp"
#include "world/types.hpp"

namespace simrip {

using Bytes = std::vector<std::uint8_t>;

//! Written once when an episode file is created.
struct EpisodeMeta {
  std::string episode_id;        //!< e.g. "reference-s1-20261213T042300Z"
  std::string scenario;          //!< built-in scenario name
  std::uint64_t seed = 0;
  std::string software_version;
  std::string started_at;        //!< wall-clock UTC, ISO 8601
  std::int64_t dt_ns = 10'000'000;
  std::int64_t keyframe_period = 50;  //!< ticks between keyframes
  std::int64_t track_period = 10;     //!< ticks between track samples (unchanged ones may be left out)
  Bytes model;                   //!< EncodeModel(WorldModel)
  std::string scene;       //!< the tabletop as scene-file JSON; empty (NULL) when there is none
  std::string scene_file;  //!< the scene file's name when recorded with --scene; empty (NULL) otherwise
};

struct ObjectRow {
  ObjectId id = 0;
  ObjectProperties properties;
  Tick first_tick = 0;
};

//! Positions and velocities go to the track as integer micrometres (per second): sensors are
//! nowhere near that fine, SQLite stores such integers in 3-4 bytes, and every answer the API
//! gives is rounded the same way, so the track and a re-simulation agree exactly.
struct TrackRow {
  ObjectId id = 0;
  Tick tick = 0;
  std::array<std::int64_t, 3> position_um{};
  std::array<std::int64_t, 3> velocity_um_s{};
  ObjectStatus status = ObjectStatus::kVisible;
  Tick last_seen = 0;  //!< the tick vision last saw the object (stored as tick - last_seen)
  bool operator==(const TrackRow&) const = default;
};

//! One command of the robot's log (sql/003_commands.sql). The command and its outcome are JSON
//! text to the store, which neither reads nor checks them.
struct CommandRow {
  std::int64_t seq = 0;  //!< 1, 2, 3, ... in the order taken up
  Tick tick = 0;         //!< the tick it took effect in
  std::string action;
  std::string command;
  std::optional<Tick> end_tick;  //!< with `outcome`, once it has ended
  std::string outcome;           //!< empty while it runs
  bool operator==(const CommandRow&) const = default;
};

inline std::int64_t ToMicro(double metres) { return std::llround(metres * 1e6); }
//! Division, not multiplication by 1e-6: it gives the double nearest the decimal value.
inline double FromMicro(std::int64_t micrometres) { return static_cast<double>(micrometres) / 1e6; }

}  // namespace simrip
