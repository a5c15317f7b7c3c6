// SimRip — tests that the OpenAPI document describes what Handle() really answers: walks every
// documented path and operation, provokes each documented status and checks the body's fields.
#include "server/openapi.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <functional>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ports/command_sink.hpp"
#include "server/handler.hpp"
#include "tests/server/fake_query_service.hpp"
#include "tests/server/server_test_util.hpp"

namespace simrip::testing {
namespace {

//! Takes every frame, or refuses each with `fail`.
class FakeFrameSink final : public FrameSink {
 public:
  std::expected<FrameAccepted, FrameRefusal> Accept(const FrameUpload& frame) override {
    if (fail) return std::unexpected(*fail);
    return FrameAccepted{frame.t + 0.01, 11, frame.t, 3};
  }
  void CountRejected(std::string_view) override {}
  IngestTally Tally() const override { return {}; }
  std::optional<FrameRefusal> fail;
};

//! Carries out every command, or refuses each with `fail`.
class FakeCommandSink final : public CommandSink {
 public:
  std::expected<CommandOutcome, CommandRefusal> Run(const RobotCommand& command) override {
    if (fail) return std::unexpected(*fail);
    CommandOutcome outcome;
    outcome.object = command.object ? command.object->id : 0;
    outcome.t_start = 1.0;
    outcome.t_end = 2.5;
    outcome.tick = 250;
    return outcome;
  }
  std::optional<CommandRefusal> fail;
};

//! The request an operation's walk sends: a POST carries its documented JSON example, or else
//! a PNG-typed body (frames).
Request RequestFor(const std::string& method, const std::string& target, const nlohmann::json& operation) {
  Request request{method == "post" ? "POST" : "GET", target, ""};
  if (method != "post") return request;
  const nlohmann::json json_body = operation.value(nlohmann::json::json_pointer("/requestBody/content/application~1json"), nlohmann::json());
  if (json_body.contains("example")) {
    request.body = json_body["example"].dump();
    request.content_type = "application/json";
  } else {
    request.body = "\x89PNG\r\n\x1a\n";
    request.content_type = "image/png";
  }
  return request;
}

//! Whether the operation documents the `episode` query parameter.
bool TakesEpisode(const nlohmann::json& operation) {
  for (const auto& parameter : operation.value("parameters", nlohmann::json::array())) {
    if (parameter.value("$ref", "") == "#/components/parameters/episode") return true;
  }
  return false;
}

class OpenApiTest : public ::testing::Test {
 protected:
  void SetUp() override { document = nlohmann::json::parse(OpenApiDocument()); }

  //! Follows "$ref": "#/components/..." within the document.
  const nlohmann::json& Resolve(const nlohmann::json& node) const {
    if (!node.contains("$ref")) return node;
    const std::string ref = node["$ref"];
    EXPECT_EQ(ref.rfind("#/", 0), 0u) << ref;
    return Resolve(document.at(nlohmann::json::json_pointer(ref.substr(1))));
  }

  //! Required and known top-level properties of a schema, through $ref and allOf.
  void Fields(const nlohmann::json& schema_node, std::set<std::string>& required,
              std::set<std::string>& known) const {
    const nlohmann::json& schema = Resolve(schema_node);
    if (schema.contains("allOf")) {
      for (const auto& part : schema["allOf"]) Fields(part, required, known);
    }
    for (const auto& name : schema.value("required", nlohmann::json::array())) {
      required.insert(name.get<std::string>());
    }
    // Bound to a name first: iterating items() of a temporary would outlive the temporary.
    const nlohmann::json properties = schema.value("properties", nlohmann::json::object());
    for (const auto& [name, property] : properties.items()) known.insert(name);
  }

  //! The target for `path` filled in from the parameters' examples.
  std::string Target(const std::string& path, const nlohmann::json& operation) const {
    std::string target = path;
    std::string query;
    for (const auto& parameter_node : operation.value("parameters", nlohmann::json::array())) {
      const nlohmann::json& parameter = Resolve(parameter_node);
      // Optional alternatives (eye and look instead of viewer) have no example: the walk leaves them out.
      if (!parameter.contains("example")) {
        EXPECT_FALSE(parameter.value("required", false)) << parameter.dump();
        continue;
      }
      const nlohmann::json& example = parameter["example"];
      const std::string value = example.is_string() ? example.get<std::string>() : example.dump();
      const std::string name = parameter["name"];
      if (parameter["in"] == "path") {
        const std::string placeholder = "{" + name + "}";
        const std::size_t at = target.find(placeholder);
        EXPECT_NE(at, std::string::npos) << placeholder << " not in " << path;
        if (at != std::string::npos) target.replace(at, placeholder.size(), value);
      } else {
        EXPECT_EQ(parameter["in"], "query");
        query += (query.empty() ? "?" : "&") + name + "=" + value;
      }
    }
    return target + query;
  }

  //! Checks a body against the documented response: required fields present, no others.
  void ExpectDocumentedBody(const nlohmann::json& documented, const Response& response) const {
    const nlohmann::json& described = Resolve(documented);
    if (described.at("content").contains("image/png")) {
      EXPECT_EQ(response.content_type, "image/png");
      EXPECT_EQ(response.body.substr(0, 8), "\x89PNG\r\n\x1a\n");
      return;
    }
    const nlohmann::json& schema = described.at("content").at("application/json").at("schema");
    std::set<std::string> required;
    std::set<std::string> known;
    Fields(schema, required, known);
    const nlohmann::json body = Body(response);
    for (const std::string& name : required) {
      EXPECT_TRUE(body.contains(name)) << "missing '" << name << "' in " << response.body;
    }
    for (const auto& [name, value] : body.items()) {
      EXPECT_TRUE(known.contains(name)) << "undocumented '" << name << "' in " << response.body;
    }
  }

  nlohmann::json document;
};

TEST_F(OpenApiTest, IsAnOpenApi3DocumentOfEveryEndpoint) {
  EXPECT_EQ(document["openapi"].get<std::string>().substr(0, 4), "3.0.");
  std::set<std::string> paths;
  for (const auto& [path, item] : document["paths"].items()) paths.insert(path);
  EXPECT_EQ(paths, (std::set<std::string>{"/v1/health", "/v1/episodes", "/v1/world", "/v1/world/track", "/v1/objects",
                                          "/v1/objects/{id}", "/v1/objects/{id}/track",
                                          "/v1/events", "/v1/relations", "/v1/render", "/v1/simulate", "/v1/commands", "/v1/live",
                                          "/v1/openapi.json", "/v1/frames"}));
}

TEST_F(OpenApiTest, TheEndpointTableIsTheDocument) {
  // Every endpoint of the API's table, its method and its query parameters, as documented; the
  // inspector page's files (outside /v1/) are not part of the API document.
  std::set<std::string> tabled;
  for (const Endpoint& endpoint : ApiEndpoints().endpoints()) {
    if (!endpoint.path.starts_with("/v1/")) continue;
    std::string method = endpoint.method;
    std::transform(method.begin(), method.end(), method.begin(), [](unsigned char c) { return std::tolower(c); });
    tabled.insert(method + " " + endpoint.path);
    const nlohmann::json operation = document["paths"].value(endpoint.path, nlohmann::json::object()).value(method, nlohmann::json());
    ASSERT_TRUE(operation.is_object()) << endpoint.method << " " << endpoint.path << " is not in the document";
    std::set<std::string> documented;
    for (const auto& parameter : operation.value("parameters", nlohmann::json::array())) {
      if (Resolve(parameter)["in"] == "query") documented.insert(Resolve(parameter)["name"].get<std::string>());
    }
    const std::vector<std::string_view> params = ParamsOf(endpoint);
    EXPECT_EQ(documented, std::set<std::string>(params.begin(), params.end())) << endpoint.method << " " << endpoint.path;
  }
  std::set<std::string> operations;
  for (const auto& [path, item] : document["paths"].items()) {
    for (const auto& [method, operation] : item.items()) {
      if (method != "parameters") operations.insert(method + " " + path);
    }
  }
  EXPECT_EQ(tabled, operations);
}

TEST_F(OpenApiTest, EveryRefResolves) {
  std::function<void(const nlohmann::json&)> walk = [&](const nlohmann::json& node) {
    if (node.is_object()) {
      if (node.contains("$ref")) {
        const std::string ref = node["$ref"];
        EXPECT_TRUE(document.contains(nlohmann::json::json_pointer(ref.substr(1)))) << ref;
      }
      for (const auto& [key, child] : node.items()) walk(child);
    } else if (node.is_array()) {
      for (const auto& child : node) walk(child);
    }
  };
  walk(document);
}

TEST_F(OpenApiTest, EveryOperationAboutAnEpisodeTakesEpisodeAndRefusesAnUnknownOne) {
  int operations = 0;
  for (const auto& [path, item] : document["paths"].items()) {
    for (const auto& [method, operation] : item.items()) {
      SCOPED_TRACE(method + " " + path);
      const bool about_the_server = path == "/v1/episodes" || path == "/v1/openapi.json" || path == "/v1/frames";
      EXPECT_EQ(TakesEpisode(operation), !about_the_server);
      if (about_the_server || operation.value("x-websocket", false)) continue;
      FakeQueryService service;
      FakeFrameSink frames;
      FakeCommandSink commands;
      const HandlerOptions options{&frames, "", &commands};
      // The walk's target names the documented example, the fake's own episode.
      Request request = RequestFor(method, Target(path, operation), operation);
      EXPECT_EQ(Handle(request, service, options).status, 200);
      const std::size_t episode = request.target.find("episode=ep-test");
      ASSERT_NE(episode, std::string::npos) << request.target;
      request.target.replace(episode, 15, "episode=nope");
      const Response refused = Handle(request, service, options);
      EXPECT_EQ(refused.status, 404);
      EXPECT_EQ(Body(refused)["error"]["code"], "unknown_episode");
      ASSERT_TRUE(operation["responses"].contains("404"));
      ++operations;
    }
  }
  EXPECT_EQ(operations, 11);
}

TEST_F(OpenApiTest, EveryOperationAnswersItsDocumentedSuccess) {
  for (const auto& [path, item] : document["paths"].items()) {
    for (const auto& [method, operation] : item.items()) {
      SCOPED_TRACE(method + " " + path);
      ASSERT_TRUE(method == "get" || method == "post") << method;
      // The WebSocket is answered by the session, not the handler: live_session_test walks it.
      if (operation.value("x-websocket", false)) continue;
      FakeQueryService service;
      FakeFrameSink frames;
      FakeCommandSink commands;
      const Response response =
          Handle(RequestFor(method, Target(path, operation), operation), service, HandlerOptions{&frames, "", &commands});
      ASSERT_EQ(response.status, 200) << response.body;
      ASSERT_TRUE(operation["responses"].contains("200"));
      ExpectDocumentedBody(operation["responses"]["200"], response);
    }
  }
}

TEST_F(OpenApiTest, EveryDocumentedErrorStatusIsReachableAndHasTheErrorShape) {
  int provoked = 0;
  for (const auto& [path, item] : document["paths"].items()) {
    for (const auto& [method, operation] : item.items()) {
      for (const auto& [status, documented] : operation["responses"].items()) {
        // 101 is the session's handshake, walked over sockets in live_session_test.
        if (status == "200" || status == "101") continue;
        SCOPED_TRACE(method + " " + path + " -> " + status);
        FakeQueryService service;
        FakeFrameSink frames;
        FakeCommandSink commands;
        HandlerOptions options{&frames, "", &commands};
        Request request = RequestFor(method, Target(path, operation), operation);
        if (status == "400") {
          request.target += (request.target.find('?') == std::string::npos ? "?" : "&") +
                            std::string("bogus=1");
        } else if (status == "404" && path == "/v1/render") {
          // Through the user's eyes when no user is tracked.
          service.with_robot = false;
          const std::size_t viewer = request.target.find("viewer=top");
          ASSERT_NE(viewer, std::string::npos);
          request.target.replace(viewer, 10, "viewer=user");
        } else if (status == "404" && request.content_type == "application/json") {
          // An unknown object named in the JSON body.
          const std::size_t named = request.body.find("\"o1\"");
          ASSERT_NE(named, std::string::npos) << "no way to provoke 404 here";
          request.body.replace(named, 4, "\"o99\"");
        } else if (status == "404") {
          // An unknown object, named in the path or in the "object" parameter; else an unknown episode.
          request.target = Target(path, operation);
          const std::size_t named = path.find("{id}") != std::string::npos ? request.target.find("/o1")
                                                                             : request.target.find("=o1");
          if (named != std::string::npos) {
            request.target.replace(named, 3, request.target.substr(named, 1) + "o99");
          } else {
            const std::size_t episode = request.target.find("episode=ep-test");
            ASSERT_NE(episode, std::string::npos) << "no way to provoke 404 here";
            request.target.replace(episode, 15, "episode=nope");
          }
        } else if (status == "426") {
          // A plain GET of the WebSocket: the walk's request as it is.
        } else if (status == "409") {
          commands.fail = CommandRefusal{409, "robot_busy", "the robot is busy"};
        } else if (status == "405") {
          request.method = method == "post" ? "GET" : "POST";
        } else if (status == "401") {
          options.token = "secret";
        } else if (status == "415") {
          request.content_type = "text/plain";
        } else if (status == "416") {
          service.fail = QueryError{QueryError::Code::kAfterLatest, "ends earlier"};
        } else if (status == "500") {
          service.fail = QueryError{QueryError::Code::kInternal, "disk gone"};
          frames.fail = FrameRefusal{500, "internal", "disk gone"};
        } else {
          FAIL() << "the test cannot provoke status " << status;
        }
        const Response response = Handle(request, service, options);
        EXPECT_EQ(std::to_string(response.status), status) << response.body;
        ExpectDocumentedBody(documented, response);
        if (status == "405") {
          EXPECT_EQ(Header(response, "Allow"), method == "post" ? "POST" : "GET");
        }
        ++provoked;
      }
    }
  }
  std::printf("%d documented error statuses provoked\n", provoked);
  EXPECT_GE(provoked, 50);
}

TEST_F(OpenApiTest, TheLiveStreamIsDocumentedAsTheWebSocketTheSessionServes) {
  // The handshake is the session's, walked over real sockets in live_session_test; here, that
  // the document says it: the upgrade, a bad rate, and a plain GET (the handler's 426).
  const nlohmann::json& live = document["paths"]["/v1/live"]["get"];
  EXPECT_TRUE(live.value("x-websocket", false));
  std::set<std::string> statuses;
  for (const auto& [status, response] : live["responses"].items()) statuses.insert(status);
  EXPECT_EQ(statuses, (std::set<std::string>{"101", "400", "426"}));
  std::set<std::string> parameters;
  for (const auto& parameter : live["parameters"]) parameters.insert(Resolve(parameter)["name"].get<std::string>());
  EXPECT_EQ(parameters, (std::set<std::string>{"rate", "objects_only", "episode"}));
}

TEST_F(OpenApiTest, DocumentedErrorCodesCoverThoseTheServerSends) {
  std::set<std::string> codes;
  for (const auto& code :
       document.at(nlohmann::json::json_pointer("/components/schemas/Error/properties/error/"
                                                "properties/code/enum"))) {
    codes.insert(code.get<std::string>());
  }
  for (const char* code : {"bad_request", "not_found", "method_not_allowed", "unknown_object",
                           "not_yet_seen", "before_history", "after_latest", "payload_too_large",
                           "header_too_large", "busy", "internal", "unauthorized",
                           "unsupported_media_type", "robot_busy", "object_gone", "object_covered", "not_holding",
                           "robot_stopped", "upgrade_required"}) {
    EXPECT_TRUE(codes.contains(code)) << code;
  }
}

TEST_F(OpenApiTest, FramesAreNotFoundOnAServerThatTakesNone) {
  FakeQueryService service;
  const Response response = Handle(RequestFor("post", "/v1/frames?t=0.1&joints=0,0,0,0,0,0,0", nlohmann::json::object()), service);
  EXPECT_EQ(response.status, 404) << response.body;
  EXPECT_NE(response.body.find("simrip ingest --serve"), std::string::npos) << response.body;
  EXPECT_FALSE(Body(Get(service, "/v1/health")).contains("ingest"));
}

}  // namespace
}  // namespace simrip::testing
