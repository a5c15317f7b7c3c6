// SimRip — scene files: a Scene read from JSON with every field checked (scene_reader.cpp,
// scene_checks.cpp), and written back (scene_writer.cpp). Reading and checking throw a Failure
// (one per file, the first found), which the functions here turn into their SceneError.
#include "plant/scenarios/scene_file.hpp"

#include <fstream>

#include "plant/scenarios/scene_format.hpp"

namespace simrip {

using scene_format::Cat;
using scene_format::Failure;
using scene_format::Num;

std::expected<Scene, SceneError> ParseScene(std::string_view json_text, std::string_view default_name) {
  try {
    Scene scene = scene_format::ReadScene(scene_format::ParsedJson(json_text), default_name);
    scene_format::CheckScene(scene);
    return scene;
  } catch (const Failure& failure) {
    return std::unexpected(failure.error);
  }
}

namespace {

std::expected<std::string, SceneError> ReadSceneText(const std::filesystem::path& path) {
  const std::string file = Cat({"'", path.string(), "'"});  // whole: a path cut short names no file
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    return std::unexpected(SceneError{"", Cat({"no scene file ", file, "; check the path"})});
  }
  if (std::filesystem::is_directory(path, error)) {
    return std::unexpected(SceneError{"", Cat({file, " is a directory; give a scene file (.json)"})});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::unexpected(SceneError{"", Cat({"cannot open ", file, "; check that it is readable"})});
  // One byte past the limit tells a file at the limit from a larger one, whatever its kind.
  std::string text(kMaxSceneFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) return std::unexpected(SceneError{"", Cat({"reading ", file, " failed"})});
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxSceneFileBytes) {
    return std::unexpected(SceneError{"", Cat({file, " is larger than ", Num(kMaxSceneFileBytes),
                                               " bytes; a scene file must be smaller"})});
  }
  return text;
}

}  // namespace

std::expected<Scene, SceneError> LoadSceneFile(const std::filesystem::path& path) {
  const std::expected<std::string, SceneError> text = ReadSceneText(path);
  if (!text) return std::unexpected(text.error());
  return ParseScene(*text, path.stem().string());
}

std::string SceneToJson(const Scene& scene) { return scene_format::SceneJson(scene).dump(2); }

std::optional<SceneError> ValidateScene(const Scene& scene) {
  try {
    scene_format::CheckScene(scene);
  } catch (const Failure& failure) {
    return failure.error;
  }
  return std::nullopt;
}

}  // namespace simrip
