#include "query/mental_drawing.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "render/render.hpp"
#include "robot/kinematics.hpp"
#include "world/self_image.hpp"
#include "world/world.hpp"

namespace simrip {
namespace {

constexpr render::Rgb kBlue{20, 40, 220};
constexpr render::Rgb kRed{230, 10, 10};
constexpr render::Rgb kGreen{20, 200, 30};

Observation Appear(Shape shape, const Vec3& position, const render::Rgb& rgb) {
  Observation o;
  o.kind = ObservationKind::kAppear;
  o.properties.shape = shape;
  o.properties.radius = 0.03;
  o.properties.size = {0.06, 0.04, 0.05};
  o.properties.color = {"c", rgb};
  o.position = position;
  return o;
}

//! o1 a blue ball, o2 a red block, o3 a green ball that is then removed, o4 a red ball out of
//! view; a robot reading and a user head. Stepped a few ticks so bodies have settled a little.
WorldState TableState(bool with_user = true) {
  World world{WorldModel{}};
  std::vector<Event> events;
  TickInput first;
  first.observations = {Appear(Shape::kBall, {0.1, 0.2, 0.03}, kBlue), Appear(Shape::kBlock, {-0.1, -0.2, 0.025}, kRed),
                        Appear(Shape::kBall, {0.2, -0.3, 0.03}, kGreen), Appear(Shape::kBall, {0.3, 0.4, 0.03}, kRed)};
  RobotReading reading;
  reading.joints = {0.0f, 0.6f, 0.8f, 0.0f, 0.5f, 0.0f, 0.0f};
  first.robot = reading;
  if (with_user) first.user_head = Vec3{0.7, 0.1, 0.4};
  world.Step(first, events);
  TickInput second;
  Observation remove;
  remove.kind = ObservationKind::kRemove;
  remove.object = 3;
  Observation unseen;
  unseen.kind = ObservationKind::kUnseen;
  unseen.object = 4;
  second.observations = {remove, unseen};
  world.Step(second, events);
  for (int i = 0; i < 3; ++i) world.Step(TickInput{}, events);
  return world.Save();
}

int Count(const render::Drawing& drawing, const render::Rgb& colour) {
  int n = 0;
  for (const render::Primitive& p : drawing.primitives) n += p.color == colour;
  return n;
}

cv::Vec3b PixelAt(const cv::Mat& bgr, const Eigen::Vector2d& uv) {
  return bgr.at<cv::Vec3b>(static_cast<int>(std::lround(uv.y())), static_cast<int>(std::lround(uv.x())));
}

cv::Mat Decode(const std::vector<unsigned char>& png) { return cv::imdecode(png, cv::IMREAD_COLOR); }

TEST(MentalDrawingTest, DrawsEveryObjectNotGoneInItsBelievedColourAndTheSelfImage) {
  const WorldState state = TableState();
  ASSERT_EQ(state.Find(4)->status, ObjectStatus::kOutOfView);
  ASSERT_EQ(state.Find(3)->status, ObjectStatus::kGone);
  const render::Drawing drawing = MentalDrawing(state, WorldModel{});
  EXPECT_EQ(Count(drawing, kBlue), 1);
  EXPECT_EQ(Count(drawing, kRed), 2);  // the block and the out-of-view ball
  EXPECT_EQ(Count(drawing, kGreen), 0);
  int cylinders = 0, boxes = 0, spheres = 0;
  for (const render::Primitive& p : drawing.primitives) {
    cylinders += std::holds_alternative<render::Cylinder>(p.shape);
    boxes += std::holds_alternative<render::Box>(p.shape);
    spheres += std::holds_alternative<render::Sphere>(p.shape);
  }
  EXPECT_EQ(cylinders, 7);
  EXPECT_EQ(boxes, 3);    // table, block, head
  EXPECT_EQ(spheres, 3);  // two balls and the user's head
  EXPECT_EQ(MentalDrawing(state, WorldModel{}, false).primitives.size(), drawing.primitives.size() - 1);
  EXPECT_EQ(MentalDrawing(TableState(false), WorldModel{}).primitives.size(), drawing.primitives.size() - 1);
}

TEST(MentalDrawingTest, ABlockIsTurnedAsItsBodyIs) {
  WorldState state;
  ObjectState block;
  block.id = 1;
  block.properties.shape = Shape::kBlock;
  block.properties.size = {0.2, 0.02, 0.02};
  block.properties.color = {"blue", kBlue};
  block.body.position = {0.0, 0.0, 0.01};
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()));
  block.body.quaternion = {q.w(), q.x(), q.y(), q.z()};
  state.objects.push_back(block);
  ViewSpec top;
  top.width = 321;
  top.height = 241;
  const cv::Mat image = Decode(RenderViewPng(state, WorldModel{}, top).value());
  const render::Camera camera = ViewCamera(state, WorldModel{}, top).value();
  // Turned a quarter, the long block lies along W's y: blue 8 cm along y, table 8 cm along x.
  EXPECT_GT(PixelAt(image, *render::Project(camera, {0.0, 0.08, 0.02}))[0], 150);
  EXPECT_LT(PixelAt(image, *render::Project(camera, {0.08, 0.0, 0.02}))[0], 150);
}

TEST(MentalDrawingTest, TheTopViewShowsTheWholeTableWithTheUserSideUp) {
  for (const auto& [width, height] : {std::pair{320, 240}, std::pair{100, 400}, std::pair{1280, 200}}) {
    ViewSpec top;
    top.width = width;
    top.height = height;
    const render::Camera camera = ViewCamera(WorldState{}, WorldModel{}, top).value();
    const Vec3 size = WorldModel{}.table_size;
    for (double sx : {-0.5, 0.5}) {
      for (double sy : {-0.5, 0.5}) {
        const Eigen::Vector2d uv = *render::Project(camera, {sx * size[0], sy * size[1], 0.0});
        EXPECT_GT(uv.x(), 0.0);
        EXPECT_LT(uv.x(), width - 1.0);
        EXPECT_GT(uv.y(), 0.0);
        EXPECT_LT(uv.y(), height - 1.0);
      }
    }
    const Eigen::Vector2d user_side = *render::Project(camera, {0.3, 0.0, 0.0});
    EXPECT_LT(user_side.y(), (height - 1) / 2.0);
  }
}

TEST(MentalDrawingTest, TheRobotViewIsTheHeadCameraOfTheHeldReading) {
  const WorldState state = TableState();
  const WorldModel model;
  ViewSpec robot;
  robot.viewer.kind = ViewerKind::kRobot;
  const render::Camera camera = ViewCamera(state, model, robot).value();
  const ArmFrames frames = ForwardKinematics(SelfImageArm(model), SensedAngles(*state.robot));
  // The camera sits on the head and looks along its gaze.
  EXPECT_LT((camera.X_WC.linear().col(2) - frames.gaze()).norm(), 1e-12);
  EXPECT_LT((camera.X_WC.translation() - frames.X_WH.translation()).norm(), model.head_size[0]);
  EXPECT_NEAR(camera.intrinsics.fx, (robot.width / 2.0) / std::tan(SelfImageArm(model).camera.horizontal_fov / 2.0),
              1e-9);
  // A green ball put on the optical axis shows in the middle of the image.
  WorldState seen = state;
  ObjectState ball = *state.Find(1);
  ball.id = 9;
  ball.properties.color.rgb = kGreen;
  const Eigen::Vector3d p = camera.X_WC * Eigen::Vector3d(0.0, 0.0, 0.3);
  ball.body.position = {p.x(), p.y(), p.z()};
  seen.objects.push_back(ball);
  const cv::Mat image = Decode(RenderViewPng(seen, model, robot).value());
  const cv::Vec3b centre = image.at<cv::Vec3b>(robot.height / 2, robot.width / 2);
  EXPECT_GT(centre[1], centre[0] + 50);
  EXPECT_GT(centre[1], centre[2] + 50);
}

TEST(MentalDrawingTest, TheUserViewLooksFromTheHeadAtTheTableCentre) {
  const WorldState state = TableState();
  ViewSpec user;
  user.viewer.kind = ViewerKind::kUser;
  const render::Camera camera = ViewCamera(state, WorldModel{}, user).value();
  EXPECT_LT((camera.X_WC.translation() - Eigen::Vector3d(0.7, 0.1, 0.4)).norm(), 1e-12);
  const Eigen::Vector2d centre = *render::Project(camera, Eigen::Vector3d::Zero());
  EXPECT_NEAR(centre.x(), (user.width - 1) / 2.0, 1e-9);
  EXPECT_NEAR(centre.y(), (user.height - 1) / 2.0, 1e-9);
  // From the user's side the robot's left (+y) is on the image's right.
  EXPECT_GT(render::Project(camera, {0.0, 0.3, 0.0})->x(), centre.x());
  // Its own head is not drawn: the table centre is the table's colour, not skin.
  const cv::Mat image = Decode(RenderViewPng(state, WorldModel{}, user).value());
  const cv::Vec3b middle = PixelAt(image, centre);
  EXPECT_NEAR(middle[2], 170 * 0.95, 30);  // red channel of the lit table
  EXPECT_NEAR(middle[0], 105 * 0.95, 30);
}

TEST(MentalDrawingTest, AFreeCameraLooksWhereItIsTold) {
  ViewSpec free;
  free.viewer.kind = ViewerKind::kEye;
  free.viewer.eye_W = {0.4, 0.6, 1.0};  // from the lit side
  free.viewer.look_W = {0.1, 0.2, 0.03};
  const WorldState state = TableState();
  const render::Camera camera = ViewCamera(state, WorldModel{}, free).value();
  const cv::Mat image = Decode(RenderViewPng(state, WorldModel{}, free).value());
  const cv::Vec3b at = PixelAt(image, *render::Project(camera, free.viewer.look_W));
  EXPECT_GT(at[0], at[2] + 150) << at;  // o1, the blue ball, in BGR
}

TEST(MentalDrawingTest, ThePngHasTheSizeAskedFor) {
  for (const auto& [width, height] : {std::pair{16, 16}, std::pair{320, 240}, std::pair{1280, 960}}) {
    ViewSpec top;
    top.width = width;
    top.height = height;
    const cv::Mat image = Decode(RenderViewPng(TableState(), WorldModel{}, top).value());
    EXPECT_EQ(image.cols, width);
    EXPECT_EQ(image.rows, height);
  }
}

TEST(MentalDrawingTest, RefusesSizesOutOfBoundsNamingTheBound) {
  for (const auto& [width, height, bound] :
       {std::tuple{15, 240, "16..1280"}, std::tuple{1281, 240, "16..1280"}, std::tuple{320, 961, "16..960"},
        std::tuple{320, 0, "16..960"}}) {
    ViewSpec view;
    view.width = width;
    view.height = height;
    const auto camera = ViewCamera(WorldState{}, WorldModel{}, view);
    ASSERT_FALSE(camera);
    EXPECT_EQ(camera.error().code, QueryError::Code::kBadRequest);
    EXPECT_NE(camera.error().message.find(bound), std::string::npos) << camera.error().message;
  }
}

TEST(MentalDrawingTest, RefusesTheUserViewWithNoUserAndFreeCamerasThatSeeNothing) {
  ViewSpec user;
  user.viewer.kind = ViewerKind::kUser;
  const auto no_user = RenderViewPng(TableState(false), WorldModel{}, user);
  ASSERT_FALSE(no_user);
  EXPECT_EQ(no_user.error().code, QueryError::Code::kNotYetSeen);
  EXPECT_NE(no_user.error().message.find("no user"), std::string::npos);

  ViewSpec free;
  free.viewer.kind = ViewerKind::kEye;
  free.viewer.eye_W = free.viewer.look_W = {0.1, 0.2, 0.3};
  EXPECT_EQ(ViewCamera(WorldState{}, WorldModel{}, free).error().code, QueryError::Code::kBadRequest);
  free.viewer.eye_W.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ViewCamera(WorldState{}, WorldModel{}, free).error().code, QueryError::Code::kBadRequest);
}

TEST(MentalDrawingTest, AnObjectViewerLooksFromItsCentreAndMustBeThere) {
  const WorldState state = TableState();
  ViewSpec from_block;
  from_block.viewer.kind = ViewerKind::kObject;
  from_block.viewer.object = 2;
  from_block.viewer.look_W = {0.1, 0.2, 0.03};  // o1, the blue ball
  const render::Camera camera = ViewCamera(state, WorldModel{}, from_block).value();
  const Vec3& p = state.Find(2)->body.position;
  EXPECT_LT((camera.X_WC.translation() - Eigen::Vector3d(p[0], p[1], p[2])).norm(), 1e-12);
  // The block it sits in does not hide the view: the ball fills the middle.
  const cv::Mat image = Decode(RenderViewPng(state, WorldModel{}, from_block).value());
  const cv::Vec3b centre = PixelAt(image, *render::Project(camera, from_block.viewer.look_W));
  EXPECT_GT(centre[0], centre[2] + 30) << centre;
  for (ObjectId id : {ObjectId{3}, ObjectId{9}}) {  // gone, never there
    from_block.viewer.object = id;
    const auto refused = ViewCamera(state, WorldModel{}, from_block);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().code, QueryError::Code::kUnknownObject);
  }
}

}  // namespace
}  // namespace simrip
