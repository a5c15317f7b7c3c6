// SimRip — shared test scaffolding for schema/: temporary directories and sample rows.
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include <memory>
#include <stdexcept>

#include "schema/episode_rows.hpp"
#include "schema/episode_store.hpp"
#include "tests/temp_folder.hpp"

namespace simrip::testing {


inline EpisodeMeta SampleMeta() {
  EpisodeMeta meta;
  meta.episode_id = "test-s1-20261213T042300Z";
  meta.scenario = "reference";
  meta.seed = 0xfedcba9876543210ULL;  // above INT64_MAX: the seed's bits must survive
  meta.software_version = "0.1.0-test";
  meta.started_at = "2026-12-13T04:23:00Z";
  meta.dt_ns = 10'000'000;
  meta.keyframe_period = 50;
  meta.track_period = 5;
  meta.model = {0x00, 0x01, 0xfe, 0xff, 0x00, 0x42};
  return meta;
}

//! A deterministic input for `tick` whose length varies, so record boundaries matter; some
//! are long enough to need a two-byte length prefix.
inline Bytes SampleInput(Tick tick) {
  const std::size_t size = tick % 17 == 0 ? 300 + static_cast<std::size_t>(tick % 50)
                                          : static_cast<std::size_t>(tick % 90);
  Bytes bytes(size);
  for (std::size_t i = 0; i < size; ++i) bytes[i] = static_cast<std::uint8_t>(tick * 31 + i);
  return bytes;
}

inline Bytes SampleState(Tick tick, std::size_t size = 5000) {
  Bytes bytes(size);
  for (std::size_t i = 0; i < size; ++i) bytes[i] = static_cast<std::uint8_t>(tick + i * 7);
  return bytes;
}

inline TrackRow SampleTrack(ObjectId id, Tick tick) {
  TrackRow row;
  row.id = id;
  row.tick = tick;
  row.position_um = {static_cast<std::int64_t>(id) * 1000 + tick, -250'000 - tick, 37'500};
  row.velocity_um_s = {tick % 7 - 3, 0, -static_cast<std::int64_t>(id) * 12'345};
  row.status = static_cast<ObjectStatus>((tick / 10 + id) % 4);
  row.last_seen = row.status == ObjectStatus::kVisible ? tick : tick - 3 * id;
  return row;
}

inline ObjectRow SampleObject(ObjectId id) {
  ObjectRow object;
  object.id = id;
  object.properties.shape = id % 2 == 0 ? Shape::kBlock : Shape::kBall;
  object.properties.radius = 0.025 + id * 1e-3;
  object.properties.size = {0.04, 0.05, 0.0612345678901234};
  object.properties.color = {"blue", {10, 20, static_cast<std::uint8_t>(200 + id)}};
  object.properties.mass = 0.1 / 3.0;
  object.first_tick = 10 * id;
  return object;
}

//! Writes `bytes` of `source` (all of it when `bytes` is npos) to `target`.
inline void CopyPrefix(const std::filesystem::path& source, const std::filesystem::path& target,
                       std::size_t bytes) {
  std::ifstream in(source, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream out(target, std::ios::binary);
  out.write(data.data(), static_cast<std::streamsize>(std::min(bytes, data.size())));
}

//! A writer for a fresh episode at `path`, or an exception saying why not.
inline std::unique_ptr<EpisodeWriter> MustCreate(const std::filesystem::path& path, const WriterOptions& options = {}) {
  auto writer = EpisodeWriter::Create(path, SampleMeta(), options);
  if (!writer) throw std::runtime_error(writer.error().message);
  return std::move(*writer);
}

//! A reader of the episode at `path`, or an exception saying why not.
inline std::unique_ptr<EpisodeReader> MustOpen(const std::filesystem::path& path) {
  auto reader = EpisodeReader::Open(path);
  if (!reader) throw std::runtime_error(reader.error().message);
  return std::move(*reader);
}

}  // namespace simrip::testing
