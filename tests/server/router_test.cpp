// SimRip — tests of path routing.
#include "server/router.hpp"

#include <gtest/gtest.h>

namespace simrip {
namespace {

TEST(RouterTest, FixedPathsMatchTheirEndpoints) {
  EXPECT_EQ(MatchRoute("/v1/health")->endpoint, Endpoint::kHealth);
  EXPECT_EQ(MatchRoute("/v1/episodes")->endpoint, Endpoint::kEpisodes);
  EXPECT_EQ(MatchRoute("/v1/world")->endpoint, Endpoint::kWorld);
  EXPECT_EQ(MatchRoute("/v1/objects")->endpoint, Endpoint::kObjects);
  EXPECT_EQ(MatchRoute("/v1/openapi.json")->endpoint, Endpoint::kOpenApi);
}

TEST(RouterTest, IdSegmentIsCapturedDecoded) {
  const auto object = MatchRoute("/v1/objects/o12");
  ASSERT_TRUE(object);
  EXPECT_EQ(object->endpoint, Endpoint::kObject);
  EXPECT_EQ(object->segment, "o12");
  const auto track = MatchRoute("/v1/objects/%6F3/track");
  ASSERT_TRUE(track);
  EXPECT_EQ(track->endpoint, Endpoint::kTrack);
  EXPECT_EQ(track->segment, "o3");
}

TEST(RouterTest, AnEncodedSlashStaysInsideItsSegment) {
  const auto match = MatchRoute("/v1/objects/o%2F1");
  ASSERT_TRUE(match);
  EXPECT_EQ(match->endpoint, Endpoint::kObject);
  EXPECT_EQ(match->segment, "o/1");
}

TEST(RouterTest, ABadEscapeIsKeptRawAndMatchesNoFixedSegment) {
  EXPECT_FALSE(MatchRoute("/v1/heal%zzth"));
  EXPECT_EQ(MatchRoute("/v1/objects/o%zz")->segment, "o%zz");
}

TEST(RouterTest, NearMissesDoNotMatch) {
  for (const char* path : {"", "//", "/web", "/web/a/b.js", "v1/health", "/v1/health/", "/v1//health", "/v1/Health",
                           "/v1/objects/o1/track/", "/v1/objects/o1/x", "/v1/world.json"}) {
    EXPECT_FALSE(MatchRoute(path)) << path;
  }
}

TEST(RouterTest, TheViewerPageIsAtTheRootAndItsFilesUnderWeb) {
  EXPECT_EQ(MatchRoute("/")->endpoint, Endpoint::kViewerPage);
  const auto file = MatchRoute("/web/viewer.js");
  ASSERT_TRUE(file);
  EXPECT_EQ(file->endpoint, Endpoint::kViewerFile);
  EXPECT_EQ(file->segment, "viewer.js");
  EXPECT_EQ(MethodOf(Endpoint::kViewerPage), "GET");
}

}  // namespace
}  // namespace simrip
