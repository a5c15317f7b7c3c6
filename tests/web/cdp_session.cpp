// SimRip tests — one Chrome DevTools Protocol session with a page target. Asynchronous Beast
// run for a bounded time, because only asynchronous operations can be abandoned: a browser that
// stops answering fails the test instead of hanging it.
#include "tests/web/cdp_session.hpp"

#include <stdexcept>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include "tests/cli/http_client.hpp"

namespace simrip::testing {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
using boost::asio::ip::tcp;
using nlohmann::json;
using std::chrono::milliseconds;

std::string PageTargetPath(std::uint16_t devtools_port) {
  const auto reply = HttpGet(devtools_port, "/json/list");
  if (!reply || reply->status != 200) {
    throw std::runtime_error("GET /json/list on chromium's DevTools port failed: " +
                             (reply ? reply->body : reply.error()));
  }
  for (const json& target : json::parse(reply->body)) {
    if (target.value("type", "") != "page") continue;
    // ws://127.0.0.1:PORT/devtools/page/ID → /devtools/page/ID
    const std::string url = target.at("webSocketDebuggerUrl");
    const std::size_t path = url.find('/', url.find("//") + 2);
    if (path != std::string::npos) return url.substr(path);
  }
  throw std::runtime_error("chromium lists no page target: " + reply->body);
}

struct CdpSession::Connection {
  boost::asio::io_context io;
  websocket::stream<beast::tcp_stream> ws{io};

  //! Runs the operation `start` begins until it completes or `timeout` passes.
  template <typename Start>
  beast::error_code Run(Start start, milliseconds timeout) {
    beast::error_code result;
    bool done = false;
    start([&](const beast::error_code& error, auto&&...) {
      result = error;
      done = true;
    });
    io.restart();
    io.run_for(timeout);
    if (done) return result;
    beast::get_lowest_layer(ws).cancel();
    io.restart();
    io.run();
    return beast::error::timeout;
  }
};

CdpSession::CdpSession(std::uint16_t port, const std::string& target_path) : connection_(std::make_unique<Connection>()) {
  Connection& c = *connection_;
  const milliseconds timeout(5000);
  const tcp::endpoint endpoint(boost::asio::ip::make_address("127.0.0.1"), port);
  if (auto error = c.Run([&](auto handler) { beast::get_lowest_layer(c.ws).async_connect(endpoint, handler); }, timeout)) {
    throw std::runtime_error("connecting to chromium's DevTools: " + error.message());
  }
  // Screenshots arrive as one base64 message of a few megabytes.
  c.ws.read_message_max(64u << 20);
  const std::string host = "127.0.0.1:" + std::to_string(port);
  if (auto error = c.Run([&](auto handler) { c.ws.async_handshake(host, target_path, handler); }, timeout)) {
    throw std::runtime_error("DevTools WebSocket handshake for " + target_path + ": " + error.message());
  }
}

CdpSession::~CdpSession() {
  beast::error_code ignored;
  beast::get_lowest_layer(connection_->ws).socket().close(ignored);
}

json CdpSession::Call(const std::string& method, const json& params, milliseconds timeout) {
  Connection& c = *connection_;
  const long id = next_id_++;
  const std::string command = json{{"id", id}, {"method", method}, {"params", params}}.dump();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const auto remaining = [&] {
    return std::max(milliseconds(1), std::chrono::duration_cast<milliseconds>(deadline - std::chrono::steady_clock::now()));
  };
  c.ws.text(true);
  if (auto error = c.Run([&](auto handler) { c.ws.async_write(boost::asio::buffer(command), handler); }, remaining())) {
    throw std::runtime_error(method + ": sending failed: " + error.message());
  }
  for (;;) {
    beast::flat_buffer buffer;
    if (auto error = c.Run([&](auto handler) { c.ws.async_read(buffer, handler); }, remaining())) {
      throw std::runtime_error(method + ": no reply: " + error.message());
    }
    json message = json::parse(beast::buffers_to_string(buffer.data()));
    // Events (no id) and replies to earlier, abandoned commands are not this reply.
    if (!message.contains("id") || message["id"] != id) continue;
    if (message.contains("error")) throw std::runtime_error(method + ": " + message["error"].dump());
    return message["result"];
  }
}

json CdpSession::Evaluate(const std::string& expression, milliseconds timeout) {
  const json result = Call("Runtime.evaluate",
                           {{"expression", expression}, {"returnByValue", true}, {"awaitPromise", true}}, timeout);
  if (result.contains("exceptionDetails")) {
    const json& details = result["exceptionDetails"];
    const json description = details.contains("exception") ? details["exception"].value("description", json()) : json();
    throw std::runtime_error("the page threw: " + (description.is_string() ? description.get<std::string>() : details.dump()));
  }
  return result["result"].value("value", json());
}

}  // namespace simrip::testing
