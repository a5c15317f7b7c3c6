// SimRip — the soak's commands: a seeded random mix of what a client asks of the robot (touch,
// grasp, lift, put at a free place or relative to other objects, weigh, look_at, release,
// stop), aimed at the objects the model holds, as /v1/commands bodies.
#pragma once

#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "soak/random_tabletop.hpp"

namespace simrip {

//! An object as GET /v1/objects shows it.
struct ModelObject {
  std::string id;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double footprint = 0.0;  //!< m: the larger of its x and y sizes
  std::string status;
};

//! The model's objects not judged gone, from a GET /v1/objects answer.
std::vector<ModelObject> ModelObjects(const nlohmann::json& answer);

struct PlannedCommand {
  std::string action;   //!< the API's name; "stop" halts a long wait sent before it
  std::string target;   //!< the model object named (touch, grasp, weigh, look_at; a put's other), or ""
  std::string placement;  //!< a put's placement relative to `target` ("next_to", ...), or ""
  std::string second;     //!< between's second other object
  nlohmann::json body;    //!< what is posted
};

//! The next command: from those that make sense while the robot holds `held` (a model id, or
//! "" for nothing), each with its weight; free places lie in `spread`'s area, where the tokens
//! were laid. A put relative to others takes any placement of docs/PLACEMENT.md but a free
//! place (`on` included: the soak stacks), its sides in the robot's view.
PlannedCommand NextCommand(std::mt19937_64& random, const std::vector<ModelObject>& objects, const std::string& held,
                           const TabletopSpread& spread);

}  // namespace simrip
