// SimRip — tests of the error boundary: status and code for each QueryError, and the body.
#include "server/errors.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace simrip {
namespace {

TEST(ErrorsTest, EachCodeHasItsStatusAndName) {
  using Code = QueryError::Code;
  EXPECT_EQ(HttpStatus(Code::kBadRequest), 400);
  EXPECT_EQ(HttpStatus(Code::kUnknownObject), 404);
  EXPECT_EQ(HttpStatus(Code::kNotYetSeen), 404);
  EXPECT_EQ(HttpStatus(Code::kBeforeHistory), 416);
  EXPECT_EQ(HttpStatus(Code::kAfterLatest), 416);
  EXPECT_EQ(HttpStatus(Code::kInternal), 500);
  EXPECT_EQ(ErrorCodeName(Code::kBadRequest), "bad_request");
  EXPECT_EQ(ErrorCodeName(Code::kUnknownObject), "unknown_object");
  EXPECT_EQ(ErrorCodeName(Code::kNotYetSeen), "not_yet_seen");
  EXPECT_EQ(ErrorCodeName(Code::kBeforeHistory), "before_history");
  EXPECT_EQ(ErrorCodeName(Code::kAfterLatest), "after_latest");
  EXPECT_EQ(ErrorCodeName(Code::kInternal), "internal");
}

TEST(ErrorsTest, BodyIsTheApiErrorShape) {
  const Response response = ErrorResponse(
      QueryError{QueryError::Code::kAfterLatest, "the episode ends at t=84.20; use t<=84.20"});
  EXPECT_EQ(response.status, 416);
  EXPECT_EQ(response.content_type, "application/json");
  EXPECT_EQ(nlohmann::json::parse(response.body),
            (nlohmann::json{{"error",
                             {{"code", "after_latest"},
                              {"message", "the episode ends at t=84.20; use t<=84.20"}}}}));
}

TEST(ErrorsTest, MessagesAreEscapedNotSpliced) {
  const Response response = ErrorResponse(400, "bad_request", "quote \" and \\ and \n newline");
  EXPECT_EQ(nlohmann::json::parse(response.body)["error"]["message"],
            "quote \" and \\ and \n newline");
}

TEST(ErrorsTest, InvalidUtf8IsReplacedNotThrown) {
  const Response response = ErrorResponse(400, "bad_request", "t=\xff\xfe");
  const nlohmann::json body = nlohmann::json::parse(response.body);
  EXPECT_EQ(body["error"]["message"], "t=\xEF\xBF\xBD\xEF\xBF\xBD");  // two U+FFFD
}

}  // namespace
}  // namespace simrip
