// SimRip — scene files: a Scene as JSON (docs/SCENES.md), read with every field checked, so a
// bad file gets one error naming the field and the reason, and nothing starts.
#pragma once

#include <expected>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "plant/scenarios/scene.hpp"

namespace simrip {

//! The largest scene file read (bytes); a larger one is refused before parsing.
inline constexpr std::size_t kMaxSceneFileBytes = 1 << 20;

struct SceneError {
  std::string field;   //!< e.g. "objects[2].color"; empty for the file as a whole
  std::string reason;  //!< e.g. "unknown colour 'pink'; use red, green, blue, yellow, purple or [r, g, b]"
  //! "objects[2].color: unknown colour 'pink'; ..." — one line.
  std::string message() const { return field.empty() ? reason : field + ": " + reason; }
};

//! Parses and validates a scene file's text (ValidateScene's checks included). `default_name`
//! names a scene whose file gives no "name".
std::expected<Scene, SceneError> ParseScene(std::string_view json_text, std::string_view default_name = "scene");

//! Reads `path` (at most kMaxSceneFileBytes) and parses it; the name defaults to the file's stem.
std::expected<Scene, SceneError> LoadSceneFile(const std::filesystem::path& path);

//! The scene as scene-file JSON, indented: ParseScene(SceneToJson(s)) == s for a valid scene.
std::string SceneToJson(const Scene& scene);

//! The checks a scene must pass before a plant is built from it: objects on the table, apart,
//! of sane size and positive mass; the seat along the far side; points the robot can face;
//! script actions naming objects that exist, in time order. The first failure, or nothing.
std::optional<SceneError> ValidateScene(const Scene& scene);

}  // namespace simrip
