// SimRip — tests of the HTTP server over real loopback sockets: keep-alive, pipelining, limits,
// garbage, the connection cap, the worker cap, the idle timeout and stopping.
#include "server/http_server.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/fake_query_service.hpp"

namespace simrip::testing {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
using boost::asio::ip::tcp;
using HttpResponse = http::response<http::string_body>;

//! A blocking test client whose reads give up after 5 s, so a misbehaving server fails the test
//! instead of hanging it.
class TestClient {
 public:
  explicit TestClient(std::uint16_t port) : stream_(io_) {
    stream_.socket().connect(tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
  }

  //! Writes raw bytes; errors (the server may close on us) are returned, not thrown.
  beast::error_code Send(std::string_view bytes) {
    beast::error_code error;
    boost::asio::write(stream_.socket(), boost::asio::buffer(bytes.data(), bytes.size()), error);
    return error;
  }

  //! Reads one response, or says why none came (end_of_stream when the server closed).
  beast::error_code Read(HttpResponse& response) {
    beast::error_code result = boost::asio::error::timed_out;
    stream_.expires_after(std::chrono::seconds(5));
    http::async_read(stream_, buffer_, response,
                     [&result](const beast::error_code& error, std::size_t) { result = error; });
    io_.restart();
    io_.run();
    return result;
  }

  //! Reads one response that must be there.
  HttpResponse Response() {
    HttpResponse response;
    const beast::error_code error = Read(response);
    EXPECT_FALSE(error) << error.message();
    return response;
  }

  //! True when the server has closed the connection cleanly (no answer, just EOF).
  bool ClosedByServer() {
    HttpResponse response;
    const beast::error_code error = Read(response);
    return error == http::error::end_of_stream;
  }

  void Close() {
    beast::error_code ignored;
    stream_.socket().close(ignored);
  }

 private:
  boost::asio::io_context io_;
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
};

std::string Get(const std::string& target, const std::string& headers = "") {
  return "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n" + headers + "\r\n";
}

std::string ErrorCode(const HttpResponse& response) {
  return nlohmann::json::parse(response.body())["error"]["code"];
}

//! FakeQueryService whose WorldAt waits until Release(), so requests pile up on the workers.
class BlockingQueryService : public FakeQueryService {
 public:
  QueryResult<WorldView> WorldAt(TimeSpec t) const override {
    {
      std::unique_lock lock(gate_);
      ++waiting_;
      changed_.notify_all();
      changed_.wait(lock, [this] { return released_; });
    }
    return FakeQueryService::WorldAt(t);
  }

  //! True once `count` calls of WorldAt are waiting (or have waited); false after 10 s.
  bool WaitForWaiting(int count) const {
    std::unique_lock lock(gate_);
    return changed_.wait_for(lock, std::chrono::seconds(10), [&] { return waiting_ >= count; });
  }

  void Release() {
    std::lock_guard lock(gate_);
    released_ = true;
    changed_.notify_all();
  }

 private:
  mutable std::mutex gate_;
  mutable std::condition_variable changed_;
  mutable int waiting_ = 0;
  bool released_ = false;
};

class HttpServerTest : public ::testing::Test {
 protected:
  void Start(HttpServerConfig config = {}) {
    server = std::make_unique<HttpServer>(service, config);
    const auto bound = server->Start("127.0.0.1", 0);
    ASSERT_TRUE(bound) << bound.error();
    port = *bound;
  }

  FakeQueryService service;
  std::unique_ptr<HttpServer> server;
  std::uint16_t port = 0;
};

TEST_F(HttpServerTest, PortZeroPicksAFreePortAndAnswersJson) {
  Start();
  ASSERT_NE(port, 0);
  TestClient client(port);
  ASSERT_FALSE(client.Send(Get("/v1/health")));
  const HttpResponse response = client.Response();
  EXPECT_EQ(response.result_int(), 200);
  EXPECT_EQ(response[http::field::content_type], "application/json");
  EXPECT_EQ(response[http::field::cache_control], "no-store");
  EXPECT_EQ(response[http::field::server], "simrip");
  EXPECT_EQ(response[http::field::content_length], std::to_string(response.body().size()));
  EXPECT_EQ(nlohmann::json::parse(response.body())["episode"], "ep-test");
}

TEST_F(HttpServerTest, ErrorsKeepTheirStatusAndHeadersOverTheWire) {
  Start();
  TestClient client(port);
  client.Send(Get("/v1/world?t=nan"));
  const HttpResponse bad = client.Response();
  EXPECT_EQ(bad.result_int(), 400);
  EXPECT_EQ(ErrorCode(bad), "bad_request");
  client.Send("POST /v1/health HTTP/1.1\r\nHost: x\r\nContent-Length: 2\r\n\r\n{}");
  const HttpResponse wrong_method = client.Response();
  EXPECT_EQ(wrong_method.result_int(), 405);
  EXPECT_EQ(wrong_method[http::field::allow], "GET");
  EXPECT_TRUE(wrong_method.keep_alive()) << "a 405 does not end the connection";
}

TEST_F(HttpServerTest, KeepAliveServesTwoRequestsOnOneConnection) {
  Start();
  TestClient client(port);
  client.Send(Get("/v1/health"));
  const HttpResponse first = client.Response();
  EXPECT_EQ(first.result_int(), 200);
  EXPECT_TRUE(first.keep_alive());
  client.Send(Get("/v1/objects/o1?t=1"));
  const HttpResponse second = client.Response();
  EXPECT_EQ(second.result_int(), 200);
  EXPECT_EQ(nlohmann::json::parse(second.body())["id"], "o1");
}

TEST_F(HttpServerTest, PipelinedRequestsAreAnsweredInOrder) {
  Start();
  TestClient client(port);
  client.Send(Get("/v1/health") + Get("/v1/objects/o2?t=3") + Get("/v1/nowhere") +
              Get("/v1/objects/o1?t=1"));
  const HttpResponse health = client.Response();
  const HttpResponse object = client.Response();
  const HttpResponse missing = client.Response();
  const HttpResponse last = client.Response();
  EXPECT_EQ(nlohmann::json::parse(health.body())["status"], "ok");
  EXPECT_EQ(nlohmann::json::parse(object.body())["id"], "o2");
  EXPECT_EQ(missing.result_int(), 404);
  EXPECT_EQ(nlohmann::json::parse(last.body())["id"], "o1");
}

TEST_F(HttpServerTest, ConnectionCloseIsHonoured) {
  Start();
  TestClient client(port);
  client.Send(Get("/v1/health", "Connection: close\r\n"));
  const HttpResponse response = client.Response();
  EXPECT_EQ(response.result_int(), 200);
  EXPECT_FALSE(response.keep_alive());
  EXPECT_TRUE(client.ClosedByServer());
}

TEST_F(HttpServerTest, Http10WithoutKeepAliveIsAnsweredThenClosed) {
  Start();
  TestClient client(port);
  client.Send("GET /v1/health HTTP/1.0\r\n\r\n");
  const HttpResponse response = client.Response();
  EXPECT_EQ(response.result_int(), 200);
  EXPECT_EQ(response.version(), 10u);
  EXPECT_TRUE(client.ClosedByServer());
}

TEST_F(HttpServerTest, OversizedHeaderGets431ThenTheConnectionCloses) {
  Start();
  TestClient client(port);
  client.Send(Get("/v1/health", "X-Pad: " + std::string(10000, 'a') + "\r\n"));
  const HttpResponse response = client.Response();
  EXPECT_EQ(response.result_int(), 431);
  EXPECT_EQ(ErrorCode(response), "header_too_large");
  EXPECT_FALSE(response.keep_alive());
  EXPECT_TRUE(client.ClosedByServer());
}

TEST_F(HttpServerTest, HeaderJustUnderTheLimitIsServed) {
  Start();
  TestClient client(port);
  client.Send(Get("/v1/health", "X-Pad: " + std::string(7000, 'a') + "\r\n"));
  EXPECT_EQ(client.Response().result_int(), 200);
}

TEST_F(HttpServerTest, OversizedBodyGets413JsonEvenWhileTheClientKeepsSending) {
  Start();
  TestClient client(port);
  const std::size_t size = 2 * 1024 * 1024;
  client.Send("POST /v1/health HTTP/1.1\r\nHost: x\r\nContent-Length: " + std::to_string(size) +
              "\r\n\r\n");
  // The server answers after the header; it drains the body it refuses, so sending it all
  // does not turn the answer into a connection reset.
  client.Send(std::string(size, 'x'));
  const HttpResponse response = client.Response();
  EXPECT_EQ(response.result_int(), 413);
  EXPECT_EQ(response[http::field::content_type], "application/json");
  EXPECT_EQ(ErrorCode(response), "payload_too_large");
  EXPECT_TRUE(client.ClosedByServer());
}

TEST_F(HttpServerTest, BodyUnderTheLimitIsAccepted) {
  Start();
  TestClient client(port);
  client.Send("GET /v1/health HTTP/1.1\r\nHost: x\r\nContent-Length: 1000\r\n\r\n" +
              std::string(1000, 'x'));
  EXPECT_EQ(client.Response().result_int(), 200);
}

TEST_F(HttpServerTest, GarbageGets400AndTheServerServesTheNextConnection) {
  Start();
  {
    TestClient client(port);
    client.Send(std::string("\x16\x03\x01\x02\x00 garbage \x01\x02\r\n\r\n", 21));
    const HttpResponse response = client.Response();
    EXPECT_EQ(response.result_int(), 400);
    EXPECT_EQ(ErrorCode(response), "bad_request");
    EXPECT_TRUE(client.ClosedByServer());
  }
  {
    TestClient client(port);
    client.Send("GET /v1/health HTTP/7.0\r\n\r\n");
    EXPECT_EQ(client.Response().result_int(), 400);
  }
  TestClient next(port);
  next.Send(Get("/v1/health"));
  EXPECT_EQ(next.Response().result_int(), 200);
}

TEST_F(HttpServerTest, ConnectionsBeyondTheCapGet503Busy) {
  HttpServerConfig config;
  config.max_connections = 2;
  Start(config);
  TestClient first(port);
  TestClient second(port);
  // A served request proves each connection holds a session slot.
  first.Send(Get("/v1/health"));
  EXPECT_EQ(first.Response().result_int(), 200);
  second.Send(Get("/v1/health"));
  EXPECT_EQ(second.Response().result_int(), 200);

  TestClient third(port);
  third.Send(Get("/v1/health"));
  const HttpResponse busy = third.Response();
  EXPECT_EQ(busy.result_int(), 503);
  EXPECT_EQ(ErrorCode(busy), "busy");
  EXPECT_EQ(busy[http::field::retry_after], "1");
  EXPECT_FALSE(busy.keep_alive());
  EXPECT_TRUE(third.ClosedByServer());

  // Freeing a slot lets a new connection in once the server has seen the close.
  first.Close();
  int status = 0;
  for (int attempt = 0; attempt < 100 && status != 200; ++attempt) {
    TestClient retry(port);
    retry.Send(Get("/v1/health"));
    // Past both caps a connection is dropped unanswered; that only means "not yet" here.
    HttpResponse response;
    status = retry.Read(response) ? 0 : response.result_int();
    if (status != 200) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(status, 200);
  // The connection that stayed open was never disturbed.
  second.Send(Get("/v1/health"));
  EXPECT_EQ(second.Response().result_int(), 200);
}

TEST(HttpServerWorkersTest, RequestsBeyondTheWorkerCapGet503BusyAndKeepTheirConnection) {
  BlockingQueryService service;
  HttpServerConfig config;
  config.workers = 2;
  config.max_queued = 2;
  HttpServer server(service, config);
  const auto port = server.Start("127.0.0.1", 0);
  ASSERT_TRUE(port) << port.error();
  // Destroyed before the server: a failed assertion must not leave Stop waiting on a handler.
  struct ReleaseOnExit {
    BlockingQueryService& service;
    ~ReleaseOnExit() { service.Release(); }
  } release_on_exit{service};

  TestClient first(*port);
  TestClient second(*port);
  first.Send(Get("/v1/world?t=1"));
  second.Send(Get("/v1/world?t=2"));
  ASSERT_TRUE(service.WaitForWaiting(2)) << "both requests should be running on the workers";

  // The io threads are free: the next requests are refused at once, whatever they ask.
  TestClient third(*port);
  third.Send(Get("/v1/world?t=3") + Get("/v1/health"));
  for (const char* which : {"world", "health"}) {
    const HttpResponse busy = third.Response();
    EXPECT_EQ(busy.result_int(), 503) << which;
    EXPECT_EQ(ErrorCode(busy), "busy") << which;
    EXPECT_EQ(busy[http::field::retry_after], "1") << which;
    EXPECT_TRUE(busy.keep_alive()) << "a full queue does not end the connection";
  }

  service.Release();
  const HttpResponse one = first.Response();
  const HttpResponse two = second.Response();
  EXPECT_EQ(one.result_int(), 200);
  EXPECT_EQ(nlohmann::json::parse(one.body())["tick"], 100);
  EXPECT_EQ(two.result_int(), 200);
  EXPECT_EQ(nlohmann::json::parse(two.body())["tick"], 200);
  third.Send(Get("/v1/world?t=3"));
  const HttpResponse three = third.Response();
  EXPECT_EQ(three.result_int(), 200);
  EXPECT_EQ(nlohmann::json::parse(three.body())["tick"], 300);
}

TEST(HttpServerWorkersTest, ZeroWorkersOrQueueIsRefusedAtStart) {
  FakeQueryService service;
  for (const auto& [workers, max_queued] :
       {std::pair{0, std::size_t{8}}, std::pair{4, std::size_t{0}}}) {
    HttpServerConfig config;
    config.workers = workers;
    config.max_queued = max_queued;
    HttpServer server(service, config);
    const auto started = server.Start("127.0.0.1", 0);
    ASSERT_FALSE(started);
    EXPECT_NE(started.error().find("1 worker"), std::string::npos) << started.error();
  }
}

TEST_F(HttpServerTest, IdleConnectionsAreClosedAfterTheReadTimeout) {
  HttpServerConfig config;
  config.read_timeout = std::chrono::milliseconds(200);
  Start(config);
  TestClient idle(port);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(idle.ClosedByServer());
  const auto waited = std::chrono::steady_clock::now() - start;
  EXPECT_GE(waited, std::chrono::milliseconds(150));
  EXPECT_LT(waited, std::chrono::seconds(4));

  // A half-sent request is dropped the same way.
  TestClient slow(port);
  slow.Send("GET /v1/hea");
  HttpResponse response;
  EXPECT_TRUE(slow.Read(response)) << "expected the connection to end without an answer";
}

TEST_F(HttpServerTest, TimeoutCountsFromTheLastRequestNotTheConnection) {
  HttpServerConfig config;
  config.read_timeout = std::chrono::milliseconds(300);
  Start(config);
  TestClient client(port);
  for (int i = 0; i < 4; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    ASSERT_FALSE(client.Send(Get("/v1/health")));
    EXPECT_EQ(client.Response().result_int(), 200) << "request " << i;
  }
}

TEST_F(HttpServerTest, ManyClientsOnManyThreadsAllGetAnswers) {
  Start();
  std::vector<std::thread> threads;
  std::atomic<int> ok{0};
  for (int t = 0; t < 6; ++t) {
    threads.emplace_back([&, t] {
      TestClient client(port);
      for (int i = 0; i < 40; ++i) {
        client.Send(Get("/v1/objects/o1?t=" + std::to_string(t) + "." + std::to_string(i % 10)));
        HttpResponse response;
        if (client.Read(response)) return;
        const nlohmann::json body = nlohmann::json::parse(response.body());
        if (response.result_int() == 200 && body["id"] == "o1") ++ok;
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(ok.load(), 6 * 40);
}

TEST_F(HttpServerTest, StartTwiceAndBadAddressesAreReported) {
  Start();
  const auto again = server->Start("127.0.0.1", 0);
  ASSERT_FALSE(again);
  EXPECT_NE(again.error().find("already started"), std::string::npos);

  HttpServer other(service);
  const auto bad = other.Start("localhost:80", 0);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().find("not an IP address"), std::string::npos);

  HttpServer clash(service);
  const auto taken = clash.Start("127.0.0.1", port);
  ASSERT_FALSE(taken);
  EXPECT_NE(taken.error().find("cannot bind"), std::string::npos) << taken.error();
}

TEST_F(HttpServerTest, StopClosesOpenConnectionsAndIsIdempotent) {
  Start();
  TestClient client(port);
  client.Send(Get("/v1/health"));
  EXPECT_EQ(client.Response().result_int(), 200);
  server->Stop();
  HttpResponse response;
  EXPECT_TRUE(client.Read(response)) << "the connection must end when the server stops";
  server->Stop();
  boost::asio::io_context io;
  tcp::socket probe(io);
  beast::error_code refused;
  probe.connect(tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port), refused);
  EXPECT_TRUE(refused) << "nothing listens after Stop";
}

}  // namespace
}  // namespace simrip::testing
