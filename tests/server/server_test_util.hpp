// SimRip — helpers shared by the server's handler-level tests.
#pragma once

#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/handler.hpp"
#include "server/http_message.hpp"

namespace simrip::testing {

inline Response Get(const QueryService& service, const std::string& target) {
  return Handle(Request{"GET", target, ""}, service);
}

inline nlohmann::json Body(const Response& response) {
  return nlohmann::json::parse(response.body);
}

inline std::optional<std::string> Header(const Response& response, const std::string& name) {
  for (const auto& [key, value] : response.headers) {
    if (key == name) return value;
  }
  return std::nullopt;
}

//! Asserts the API's error shape: status, {"error":{"code","message"}}, message mentioning `part`.
inline void ExpectError(const Response& response, int status, const std::string& code,
                        const std::string& part = "") {
  EXPECT_EQ(response.status, status) << response.body;
  EXPECT_EQ(response.content_type, "application/json");
  const nlohmann::json body = Body(response);
  ASSERT_TRUE(body.contains("error")) << response.body;
  EXPECT_EQ(body.size(), 1u) << response.body;
  EXPECT_EQ(body["error"]["code"], code) << response.body;
  ASSERT_TRUE(body["error"]["message"].is_string());
  EXPECT_NE(body["error"]["message"].get<std::string>().find(part), std::string::npos)
      << "message should mention '" << part << "': " << response.body;
}

}  // namespace simrip::testing
