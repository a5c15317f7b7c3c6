// SimRip — "glance_and_drag": the robot watches the user first, so the model tracks their
// head, then looks at a table of five tokens; 2.5 s in the user drags the red ball about
// 0.25 m toward their edge past the others, to where the look still sees it. The scene for
// questions from the user's point of view ("what is on my left") and the demo's default. The
// other tokens lie clear of the hand's path: a block in it would be pushed along unseen under
// the palm.
#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"
#include "plant/scenarios/scene_actions.hpp"

namespace simrip {

Scene GlanceAndDragScene(std::uint64_t) {
  Scene scene;
  scene.look_at = {0.75, 0.0, 0.3};
  scene.objects = {
      TokenBall("red ball", "red", 0.06, 0.05, -0.05, 0.1),
      TokenBlock("blue block", "blue", 0.05, 0.1, 0.1, -0.15),
      TokenBall("green ball", "green", 0.06, 0.05, -0.15, -0.05),
      TokenBlock("yellow block", "yellow", 0.04, 0.08, 0.2, -0.03),
      TokenBall("purple ball", "purple", 0.06, 0.05, 0.05, -0.2),
  };
  scene.actions = {
      UserWait(2.5),
      Drag("red ball", DragPointForHandAt(scene.objects.front(), 0.22), 0.15),
      RobotWait(0.5),
      LookAt({0.025, -0.05, 0.0}),  // the middle of the five
  };
  return scene;
}

}  // namespace simrip
