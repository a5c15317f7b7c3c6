// SimRip — what the language client knows of the world: the server's memory, read over the
// API (objects at a time, relations from a viewer, events, what the robot held, predictions)
// and cached for the length of one utterance, so grounding asks for each fact once.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "clients/language/api_client.hpp"

namespace simrip::language {

using Point = std::array<double, 3>;

//! An object as the mental model believed it at one time (/v1/objects).
struct ObjectRecord {
  std::string id;
  std::string shape;        //!< "ball" or "block"
  std::string colour_name;  //!< the vision's name for its colour
  std::array<int, 3> rgb{};  //!< the vision's measured colour
  Point size{};             //!< full extents; a ball's diameter on each axis
  Point position{};
  std::string status;       //!< visible, out_of_view, occluded, gone
  std::optional<double> weight;  //!< kg, once weighed
  std::string weight_category;   //!< the server's "heavy" or "light" for `weight`
  double Volume() const { return size[0] * size[1] * size[2]; }
};

//! One object's place in a relation's answer (/v1/relations).
struct RelationHit {
  std::string id;
  double score = 0.0;
  Point in_view{};  //!< the object in the viewer's frame: +x forward, +y left
};

//! A viewer's frame on the table (/v1/relations' "frame").
struct ViewFrame {
  Point origin{};
  Point forward{};
  Point left{};
  //! p's coordinates in the frame: forward, left, up.
  Point InView(const Point& p) const;
};

struct EventRecord {
  double t = 0.0;
  std::string type;
  std::string object;
};

class Memory {
 public:
  explicit Memory(ApiClient& api) : api_(api) {}

  //! Forgets what was read: the next utterance sees the world afresh.
  void Refresh();
  //! The latest tick's time, read once per refresh: "now" for the whole utterance.
  ApiResult<double> Now();
  ApiResult<std::vector<ObjectRecord>> ObjectsAt(double t);
  //! The objects the model had at `t` that are not gone.
  ApiResult<std::vector<ObjectRecord>> PresentAt(double t);
  //! `viewer` is the viewer's query parameters ("viewer=user", or "eye=x,y,z&look=x,y,z");
  //! `ref` "viewer" or an object id; `ref2` the second object of between, empty otherwise.
  ApiResult<std::vector<RelationHit>> Relation(double t, const std::string& viewer, const std::string& relation,
                                               const std::string& ref, const std::string& ref2 = {});
  //! The user's frame at `t` ("viewer=user").
  ApiResult<ViewFrame> UserFrame(double t);
  //! Every event of `type` up to now, oldest first.
  ApiResult<std::vector<EventRecord>> Events(const std::string& type);
  //! The id the robot held at `t`, if any.
  ApiResult<std::optional<std::string>> HeldAt(double t);
  //! Where the user's head and the robot's head camera were at `t`.
  ApiResult<std::optional<Point>> UserHeadAt(double t);
  ApiResult<Point> RobotHeadAt(double t);
  //! Where `id` will be `horizon` seconds after now, by the server's re-simulation.
  ApiResult<Point> PredictedPosition(const std::string& id, double horizon);
  //! The first time the model had any object (the start of what it remembers).
  ApiResult<double> Start();

  ApiClient& api() { return api_; }

 private:
  ApiResult<nlohmann::json> WorldAt(double t);

  ApiClient& api_;
  std::optional<double> now_;
  std::map<double, std::vector<ObjectRecord>> objects_;
  std::map<std::tuple<double, std::string, std::string, std::string, std::string>, nlohmann::json> relations_;
  std::map<std::string, std::vector<EventRecord>> events_;
  std::map<double, nlohmann::json> worlds_;
};

//! "t=12.34" in the API's time syntax.
std::string TimeParam(double t);

}  // namespace simrip::language
