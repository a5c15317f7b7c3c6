// SimRip — tests of GET /v1/render over the fake episode: o1 a blue ball, o2 a red block out of view.
#include "server/handler.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "query/mental_drawing.hpp"
#include "tests/server/fake_query_service.hpp"
#include "tests/server/server_test_util.hpp"

namespace simrip::testing {
namespace {

Response Render(const QueryService& service, const std::string& query) {
  return Handle(Request{"GET", "/v1/render?" + query, ""}, service);
}

cv::Mat Decode(const Response& response) {
  const std::vector<unsigned char> bytes(response.body.begin(), response.body.end());
  return cv::imdecode(bytes, cv::IMREAD_COLOR);
}

//! The BGR pixel where p_W lands in `view` of the fake state at t.
cv::Vec3b PixelOf(const cv::Mat& image, const FakeQueryService& service, double t, const ViewSpec& view,
                  const Eigen::Vector3d& p_W) {
  const WorldState state = service.StateAt(TimeSpec::At(t))->state;
  const Eigen::Vector2d uv = *render::Project(*ViewCamera(state, service.Model(), view), p_W);
  return image.at<cv::Vec3b>(static_cast<int>(std::lround(uv.y())), static_cast<int>(std::lround(uv.x())));
}

TEST(RenderEndpoint, AnswersAPngOfTheSizeAskedWithTheStatesTime) {
  FakeQueryService service;
  const Response response = Render(service, "t=2&viewer=top&width=200&height=100");
  ASSERT_EQ(response.status, 200) << response.body;
  EXPECT_EQ(response.content_type, "image/png");
  const cv::Mat image = Decode(response);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 200);
  EXPECT_EQ(image.rows, 100);
  EXPECT_EQ(Header(response, "X-SimRip-Tick"), "200");
  EXPECT_EQ(Header(response, "X-SimRip-T"), "2.0");
  const auto calls = service.QueryCalls();
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0].method, "StateAt");
  EXPECT_EQ(calls[0].t.seconds, 2.0);
}

TEST(RenderEndpoint, DefaultsToTheLatestTopViewAt320x240) {
  FakeQueryService service;
  const cv::Mat image = Decode(Render(service, ""));
  EXPECT_EQ(image.cols, 320);
  EXPECT_EQ(image.rows, 240);
  EXPECT_TRUE(service.QueryCalls().at(0).t.latest);
}

TEST(RenderEndpoint, FromAboveTheBlueBallIsBlueAndTheOutOfViewRedBlockIsDrawnToo) {
  FakeQueryService service;
  const cv::Mat image = Decode(Render(service, "t=2&viewer=top"));
  const ViewSpec top;
  const cv::Vec3b ball = PixelOf(image, service, 2.0, top, {0.2, 0.2, 0.06});  // o1's top
  EXPECT_GT(ball[0], 150) << ball;  // BGR
  EXPECT_LT(ball[2], 60) << ball;
  const cv::Vec3b block = PixelOf(image, service, 2.0, top, {-0.1, -0.2, 0.06});  // o2, out of view
  EXPECT_GT(block[2], 150) << block;
  EXPECT_LT(block[0], 60) << block;
  // At t=1 o2 has not appeared: the table shows there.
  const cv::Vec3b before = PixelOf(Decode(Render(service, "t=1&viewer=top")), service, 1.0, top, {-0.1, -0.2, 0.0});
  EXPECT_NEAR(before[2], before[1] + 30, 20) << before;  // the table's red over green
}

TEST(RenderEndpoint, AFreeCameraSeesWhatItLooksAt) {
  FakeQueryService service;
  const cv::Mat image = Decode(Render(service, "t=2&eye=0.5,0.5,0.8&look=0.2,0.2,0.03&width=161&height=121"));
  ASSERT_FALSE(image.empty());
  const cv::Vec3b centre = image.at<cv::Vec3b>(60, 80);
  EXPECT_GT(centre[0], centre[2] + 100) << centre;  // o1, blue
}

TEST(RenderEndpoint, AnObjectViewerLooksFromTheObjectAtItsLookPoint) {
  FakeQueryService service;
  const Response response = Render(service, "t=2&viewer=o2&look=0.2,0.2,0.03&width=161&height=121");
  ASSERT_EQ(response.status, 200) << response.body;
  const cv::Vec3b centre = Decode(response).at<cv::Vec3b>(60, 80);
  EXPECT_GT(centre[0], centre[2] + 30) << centre;  // o1, blue, seen from o2
  ExpectError(Render(service, "t=2&viewer=o2"), 400, "bad_request", "needs look=x,y,z");
  ExpectError(Render(service, "t=2&viewer=o9&look=0,0,0"), 404, "unknown_object", "o9 is not in the model at t=2.00");
  ExpectError(Render(service, "t=1&viewer=o2&look=0,0,0"), 404, "unknown_object", "o2");
}

TEST(RenderEndpoint, TheRobotAndUserViewersRender) {
  FakeQueryService service;
  for (const std::string viewer : {"robot", "user"}) {
    const Response response = Render(service, "t=2&viewer=" + viewer);
    ASSERT_EQ(response.status, 200) << viewer << ": " << response.body;
    EXPECT_EQ(Decode(response).cols, 320) << viewer;
  }
}

TEST(RenderEndpoint, TheUserViewNeedsATrackedUser) {
  FakeQueryService service;
  service.with_robot = false;
  ExpectError(Render(service, "t=2&viewer=user"), 404, "not_yet_seen", "no user is tracked at t=2.00");
  EXPECT_EQ(Render(service, "t=2&viewer=top").status, 200);
}

TEST(RenderEndpoint, RefusesUnknownViewersAndParameters) {
  FakeQueryService service;
  ExpectError(Render(service, "viewer=side"), 400, "bad_request", "user, robot, top");
  ExpectError(Render(service, "viewer=top&zoom=2"), 400, "bad_request", "'zoom'");
}

TEST(RenderEndpoint, RefusesBadEyeAndLook) {
  FakeQueryService service;
  ExpectError(Render(service, "eye=1,0,1"), 400, "bad_request", "eye needs a look point");
  ExpectError(Render(service, "look=0,0,0"), 400, "bad_request", "eye is missing");
  ExpectError(Render(service, "viewer=top&eye=1,0,1&look=0,0,0"), 400, "bad_request", "not both");
  ExpectError(Render(service, "viewer=top&look=0,0,0"), 400, "bad_request", "look is only for");
  ExpectError(Render(service, "eye=1,0,1&look=1,0,1"), 400, "bad_request", "same point");
  ExpectError(Render(service, "eye=1,0&look=0,0,0"), 400, "bad_request", "three numbers");
  ExpectError(Render(service, "eye=1,0,1,2&look=0,0,0"), 400, "bad_request", "three numbers");
  ExpectError(Render(service, "eye=nan,0,1&look=0,0,0"), 400, "bad_request", "eye");
  ExpectError(Render(service, "eye=1,0,1&look=0,x,0"), 400, "bad_request", "look");
}

TEST(RenderEndpoint, RefusesSizesOutsideTheBoundsNamingThem) {
  FakeQueryService service;
  ExpectError(Render(service, "width=2000"), 400, "bad_request", "16..1280");
  ExpectError(Render(service, "width=8"), 400, "bad_request", "16..1280");
  ExpectError(Render(service, "height=961"), 400, "bad_request", "16..960");
  ExpectError(Render(service, "width=320.5"), 400, "bad_request", "whole number");
  ExpectError(Render(service, "height=1e300"), 400, "bad_request", "whole number");
  ExpectError(Render(service, "width=wide"), 400, "bad_request", "width");
}

TEST(RenderEndpoint, TimesOutsideTheEpisodeComeBackAsTheServiceSaysThem) {
  FakeQueryService service;
  ExpectError(Render(service, "t=20"), 416, "after_latest");
  ExpectError(Render(service, "t=-1"), 416, "before_history");
  service.fail = QueryError{QueryError::Code::kInternal, "disk on fire"};
  ExpectError(Render(service, "t=1"), 500, "internal", "disk on fire");
}

}  // namespace
}  // namespace simrip::testing
