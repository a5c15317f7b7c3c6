// SimRip — the viewer a request names.
#include "server/viewer_params.hpp"

#include "server/endpoint_support.hpp"

namespace simrip {

QueryResult<Eigen::Vector3d> ParsePoint(std::string_view name, std::string_view text) {
  Eigen::Vector3d point;
  std::string_view rest = text;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = rest.find(',');
    if ((i < 2) == (comma == std::string_view::npos)) {
      return std::unexpected(BadRequestError(std::string(name) + "=" + std::string(text.substr(0, 40)) +
                                 " is not a point; give three numbers x,y,z, metres in the table frame, e.g. " +
                                 std::string(name) + "=0.8,0,0.5"));
    }
    const QueryResult<double> value = ParseDecimal(name, rest.substr(0, comma));
    if (!value) return std::unexpected(value.error());
    point[i] = *value;
    if (i < 2) rest.remove_prefix(comma + 1);
  }
  return point;
}

QueryResult<ViewerSpec> ParseViewerParams(const QueryParams& params, bool required) {
  const std::string* name = params.Find("viewer");
  const std::string* eye = params.Find("eye");
  const std::string* look = params.Find("look");
  ViewerSpec viewer;
  if (name != nullptr && *name == "eye" && eye == nullptr) {
    return std::unexpected(BadRequestError("viewer=eye needs eye=x,y,z&look=x,y,z"));
  }
  if (eye != nullptr) {
    if (name != nullptr && *name != "eye") {
      return std::unexpected(BadRequestError("give either viewer=" + name->substr(0, 40) + " or eye=x,y,z&look=x,y,z, not both"));
    }
    if (look == nullptr) return std::unexpected(BadRequestError("eye needs a look point: eye=x,y,z&look=x,y,z"));
    const QueryResult<Eigen::Vector3d> eye_W = ParsePoint("eye", *eye);
    if (!eye_W) return std::unexpected(eye_W.error());
    viewer.kind = ViewerKind::kEye;
    viewer.eye_W = *eye_W;
  } else if (name == nullptr) {
    if (look != nullptr) return std::unexpected(BadRequestError("look is for eye=x,y,z or an object viewer; eye is missing"));
    if (required) return std::unexpected(BadRequestError("viewer is required: " + std::string(kViewerChoices)));
    return viewer;
  } else if (const std::optional<ViewerKind> kind = ParseViewerName(*name)) {
    if (look != nullptr) return std::unexpected(BadRequestError("look is only for eye=x,y,z or an object viewer, not viewer=" + *name));
    viewer.kind = *kind;
    return viewer;
  } else if (ParseObjectId(*name)) {
    const QueryResult<ObjectId> id = ParseId(*name);
    if (!id) return std::unexpected(id.error());
    if (look == nullptr) {
      return std::unexpected(BadRequestError("an object has no gaze of its own: viewer=" + *name + " needs look=x,y,z, the point it faces"));
    }
    viewer.kind = ViewerKind::kObject;
    viewer.object = *id;
  } else {
    return std::unexpected(BadRequestError("unknown viewer '" + name->substr(0, 40) + "'; viewer is " + std::string(kViewerChoices)));
  }
  const QueryResult<Eigen::Vector3d> look_W = ParsePoint("look", *look);
  if (!look_W) return std::unexpected(look_W.error());
  viewer.look_W = *look_W;
  return viewer;
}

}  // namespace simrip
