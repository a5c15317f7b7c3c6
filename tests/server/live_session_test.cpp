// SimRip — tests of GET /v1/live over real sockets: a WebSocket client against HttpServer over an
// episode whose latest tick the test advances.
#include "server/live_session.hpp"

#include <chrono>
#include <mutex>
#include <stdexcept>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/http_server.hpp"

namespace simrip::testing {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using boost::asio::ip::tcp;

//! A recording episode whose latest tick moves only when the test says, each state holding
//! `objects` identical balls (many make messages large enough to fill socket buffers).
class SteppedQueryService : public QueryService {
 public:
  explicit SteppedQueryService(std::size_t objects = 2) {
    for (std::size_t i = 0; i < objects; ++i) {
      ObjectView object;
      object.id = static_cast<ObjectId>(i + 1);
      object.properties.radius = 0.03;
      object.position = {0.1, 0.2, 0.03};
      objects_.push_back(object);
    }
  }

  void Advance() {
    std::lock_guard lock(mutex_);
    ++tick_;
  }

  void StopRecording() {
    std::lock_guard lock(mutex_);
    recording_ = false;
  }

  //! From now on WorldAt throws, as a store whose file fails might.
  void Break() {
    std::lock_guard lock(mutex_);
    broken_ = true;
  }

  QueryResult<EpisodeStatus> Status() const override {
    std::lock_guard lock(mutex_);
    return EpisodeStatus{"ep-live", tick_, Seconds(tick_), recording_};
  }

  QueryResult<WorldView> WorldAt(TimeSpec t) const override {
    if (!t.latest) return Unsupported();
    WorldView world;
    {
      std::lock_guard lock(mutex_);
      if (broken_) throw std::runtime_error("the episode file is gone");
      world.tick = tick_;
    }
    world.t = Seconds(world.tick);
    world.objects = objects_;
    return world;
  }

  QueryResult<EpisodeInfo> Episode() const override { return Unsupported(); }
  QueryResult<ObjectAtTime> ObjectAt(ObjectId, TimeSpec) const override { return Unsupported(); }
  QueryResult<std::vector<TrackSample>> Track(ObjectId, TimeSpec, TimeSpec,
                                              double) const override {
    return Unsupported();
  }
  QueryResult<std::vector<EventAtTime>> Events(TimeSpec, TimeSpec, std::optional<EventType>,
                                               std::optional<ObjectId>) const override {
    return Unsupported();
  }
  QueryResult<StateAtTime> StateAt(TimeSpec) const override { return Unsupported(); }
  const WorldModel& Model() const override { return model_; }

 private:
  static double Seconds(Tick tick) { return static_cast<double>(tick) * 0.01; }
  static std::unexpected<QueryError> Unsupported() {
    return std::unexpected(QueryError{QueryError::Code::kInternal, "not part of this fake"});
  }

  mutable std::mutex mutex_;
  Tick tick_ = 0;
  bool recording_ = true;
  bool broken_ = false;
  std::vector<ObjectView> objects_;
  WorldModel model_;
};

//! Runs one async operation on `io` to completion; the stream's 20 s expiry turns a server that
//! never answers into a failed test instead of a hung one.
template <typename Stream, typename Start>
beast::error_code RunOne(boost::asio::io_context& io, Stream& stream, Start start) {
  beast::error_code result = boost::asio::error::timed_out;
  beast::get_lowest_layer(stream).expires_after(std::chrono::seconds(20));
  start([&result](const beast::error_code& error, auto&&...) { result = error; });
  io.restart();
  io.run();
  return result;
}

//! A WebSocket client of /v1/live; blocking calls with a 20 s limit each.
class LiveClient {
 public:
  //! Connects; a non-zero `receive_buffer` shrinks the socket's buffer so a client that does
  //! not read backs the server up after a few messages.
  explicit LiveClient(std::uint16_t port, int receive_buffer = 0) : ws_(io_) {
    tcp::socket& socket = beast::get_lowest_layer(ws_).socket();
    socket.open(tcp::v4());
    if (receive_buffer > 0) socket.set_option(tcp::socket::receive_buffer_size(receive_buffer));
    socket.connect(tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
  }

  //! The opening handshake for `target`; `refusal` gets the server's answer when it declines.
  beast::error_code Handshake(const std::string& target, websocket::response_type& refusal) {
    return RunOne(io_, ws_, [&](auto handler) {
      ws_.async_handshake(refusal, "127.0.0.1", target, std::move(handler));
    });
  }

  void Open(const std::string& target) {
    websocket::response_type refusal;
    const beast::error_code error = Handshake(target, refusal);
    ASSERT_FALSE(error) << error.message() << ": " << refusal;
  }

  //! Reads one message into `message`, or says why none came (closed: see Reason()).
  beast::error_code Read(nlohmann::json& message) {
    buffer_.clear();
    const beast::error_code error =
        RunOne(io_, ws_, [&](auto handler) { ws_.async_read(buffer_, std::move(handler)); });
    if (!error) message = nlohmann::json::parse(beast::buffers_to_string(buffer_.data()));
    return error;
  }

  //! The next message's tick, or -1 (with a test failure) when none came.
  long long NextTick() {
    nlohmann::json message;
    const beast::error_code error = Read(message);
    EXPECT_FALSE(error) << error.message();
    return error ? -1 : message["tick"].get<long long>();
  }

  //! Reads until the server's close frame and answers its reason (code 0 if none came).
  websocket::close_reason ReadUntilClosed() {
    nlohmann::json ignored;
    beast::error_code error;
    for (int i = 0; i < 100'000 && !error; ++i) error = Read(ignored);
    EXPECT_EQ(error, websocket::error::closed) << error.message();
    return ws_.reason();
  }

 private:
  boost::asio::io_context io_;
  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
};

class LiveSessionTest : public ::testing::Test {
 protected:
  void Start(std::size_t objects = 2) {
    service = std::make_unique<SteppedQueryService>(objects);
    server = std::make_unique<HttpServer>(*service);
    const auto bound = server->Start("127.0.0.1", 0);
    ASSERT_TRUE(bound) << bound.error();
    port = *bound;
  }

  std::unique_ptr<SteppedQueryService> service;
  std::unique_ptr<HttpServer> server;
  std::uint16_t port = 0;
};

TEST_F(LiveSessionTest, StreamsEachNewTickOnceInOrder) {
  Start();
  LiveClient client(port);
  client.Open("/v1/live?rate=50");
  nlohmann::json first;
  ASSERT_FALSE(client.Read(first));
  EXPECT_EQ(first["tick"], 0);
  EXPECT_EQ(first["t"], 0.0);
  EXPECT_EQ(first["objects"].size(), 2u);
  EXPECT_TRUE(first.contains("robot")) << "a whole world state, as GET /v1/world answers";
  // The next message waits for the next tick: the polls in between find nothing new.
  for (long long tick = 1; tick <= 5; ++tick) {
    service->Advance();
    EXPECT_EQ(client.NextTick(), tick);
  }
}

TEST_F(LiveSessionTest, ObjectsOnlySendsTimeTickAndObjects) {
  Start();
  LiveClient client(port);
  client.Open("/v1/live?objects_only=true&rate=0.1");
  nlohmann::json message;
  ASSERT_FALSE(client.Read(message)) << "the first state goes at once, whatever the rate";
  EXPECT_EQ(message.size(), 3u) << message.dump();
  EXPECT_TRUE(message.contains("t") && message.contains("tick") && message.contains("objects"));
}

TEST_F(LiveSessionTest, TheEndOfRecordingSendsTheLastTickThenClosesNormally) {
  Start();
  LiveClient client(port);
  client.Open("/v1/live?rate=50");
  EXPECT_EQ(client.NextTick(), 0);
  service->Advance();
  service->StopRecording();
  EXPECT_EQ(client.NextTick(), 1);
  const websocket::close_reason reason = client.ReadUntilClosed();
  EXPECT_EQ(reason.code, websocket::close_code::normal);
  EXPECT_EQ(reason.reason, "recording ended");
  EXPECT_EQ(server->LiveDropped(), 0u);
}

TEST_F(LiveSessionTest, AStoreThatThrowsEndsTheStreamWithAnInternalError) {
  Start();
  LiveClient client(port);
  client.Open("/v1/live?rate=50");
  EXPECT_EQ(client.NextTick(), 0);
  service->Break();
  EXPECT_EQ(client.ReadUntilClosed().code, websocket::close_code::internal_error);
}

TEST_F(LiveSessionTest, BadParametersAre400BeforeTheUpgrade) {
  Start();
  for (const char* query : {"rate=0", "rate=0.09", "rate=51", "rate=abc", "rate=", "rate=nan",
                            "objects_only=yes", "speed=5", "rate=5&rate=6"}) {
    LiveClient client(port);
    websocket::response_type refusal;
    EXPECT_EQ(client.Handshake(std::string("/v1/live?") + query, refusal),
              websocket::error::upgrade_declined)
        << query;
    EXPECT_EQ(refusal.result_int(), 400) << query;
    EXPECT_EQ(nlohmann::json::parse(refusal.body())["error"]["code"], "bad_request") << query;
  }
  for (const char* query : {"rate=0.1", "rate=50", "objects_only", "objects_only=false"}) {
    LiveClient client(port);
    client.Open(std::string("/v1/live?") + query);
    EXPECT_EQ(client.NextTick(), 0) << query;
  }
}

TEST_F(LiveSessionTest, AnUnknownEpisodeIs404BeforeTheUpgradeAndTheServedOneStreams) {
  Start();
  LiveClient refused(port);
  websocket::response_type refusal;
  EXPECT_EQ(refused.Handshake("/v1/live?episode=ep-other", refusal), websocket::error::upgrade_declined);
  EXPECT_EQ(refusal.result_int(), 404);
  EXPECT_EQ(nlohmann::json::parse(refusal.body())["error"]["code"], "unknown_episode");
  LiveClient client(port);
  client.Open("/v1/live?episode=ep-live&rate=50");
  EXPECT_EQ(client.NextTick(), 0);
}

TEST_F(LiveSessionTest, APlainGetIs426UpgradeRequired) {
  Start();
  boost::asio::io_context io;
  beast::tcp_stream stream(io);
  stream.connect(tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
  http::request<http::empty_body> request{http::verb::get, "/v1/live?rate=5", 11};
  request.set(http::field::host, "127.0.0.1");
  http::write(stream, request);
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  ASSERT_FALSE(RunOne(io, stream, [&](auto handler) {
    http::async_read(stream, buffer, response, std::move(handler));
  }));
  EXPECT_EQ(response.result_int(), 426);
  EXPECT_EQ(response[http::field::upgrade], "websocket");
  EXPECT_EQ(nlohmann::json::parse(response.body())["error"]["code"], "upgrade_required");
  EXPECT_TRUE(response.keep_alive());
}

TEST_F(LiveSessionTest, AClientThatDoesNotReadIsDroppedWhileAnotherKeepsReceiving) {
  // ~600 KB a state: a few fill the kernel's buffers of a client with a tiny receive buffer,
  // then the session's backlog fills, whatever the timing.
  Start(3000);
  LiveClient slow(port, 4096);
  slow.Open("/v1/live?rate=50&objects_only=true");
  LiveClient reader(port);
  reader.Open("/v1/live?rate=50&objects_only=true");
  long long tick = reader.NextTick();
  for (int step = 0; step < 2000 && server->LiveDropped() == 0; ++step) {
    service->Advance();
    ++tick;
    // Reading each state before the next keeps the reader itself never behind.
    ASSERT_EQ(reader.NextTick(), tick);
  }
  ASSERT_EQ(server->LiveDropped(), 1u) << "the client that never reads is dropped";

  service->Advance();
  EXPECT_EQ(reader.NextTick(), tick + 1) << "the reader still gets every state";

  // Once it reads, the dropped client gets what was in flight, then the close frame.
  const websocket::close_reason reason = slow.ReadUntilClosed();
  EXPECT_EQ(reason.code, websocket::close_code::policy_error);
  EXPECT_FALSE(reason.reason.empty());
  EXPECT_EQ(server->LiveDropped(), 1u);
}

}  // namespace
}  // namespace simrip::testing
