// SimRip tests — a minimal HTTP/1.1 client for talking to a spawned `simrip` over loopback.
// Asynchronous Beast driven step by step, because only asynchronous operations honour the
// stream's timeout: a server that stops answering fails the test instead of hanging it.
#include "tests/cli/http_client.hpp"

#include <algorithm>
#include <cctype>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

namespace simrip::testing {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
using boost::asio::ip::tcp;

std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

}  // namespace

std::expected<HttpReply, std::string> HttpExchange(std::uint16_t port, const std::string& raw,
                                                   std::chrono::milliseconds timeout) {
  boost::asio::io_context io;
  beast::tcp_stream stream(io);
  beast::error_code result;
  // Runs the one operation just started to completion (or to its timeout).
  const auto finish = [&] {
    io.restart();
    io.run();
    return result;
  };

  stream.expires_after(timeout);
  stream.async_connect(tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port),
                       [&](const beast::error_code& error) { result = error; });
  if (finish()) return std::unexpected("connect: " + result.message());

  stream.expires_after(timeout);
  boost::asio::async_write(stream, boost::asio::buffer(raw),
                           [&](const beast::error_code& error, std::size_t) { result = error; });
  // A server refusing an oversized request may answer and close before taking all of it;
  // the answer is still worth reading, so a failed write is only reported if no answer comes.
  const beast::error_code write_error = finish();

  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.body_limit(64 * 1024 * 1024);
  stream.expires_after(timeout);
  http::async_read(stream, buffer, parser, [&](const beast::error_code& error, std::size_t) { result = error; });
  if (finish()) {
    return std::unexpected("read: " + result.message() +
                           (write_error ? " (after write: " + write_error.message() + ")" : ""));
  }
  const auto& message = parser.get();
  HttpReply reply;
  reply.status = static_cast<int>(message.result_int());
  reply.body = message.body();
  reply.keep_alive = message.keep_alive();
  for (const auto& field : message) reply.headers[Lower(std::string(field.name_string()))] = std::string(field.value());
  beast::error_code ignored;
  stream.socket().shutdown(tcp::socket::shutdown_both, ignored);
  return reply;
}

std::expected<HttpReply, std::string> HttpGet(std::uint16_t port, const std::string& target,
                                              std::chrono::milliseconds timeout) {
  return HttpExchange(port, "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n", timeout);
}

}  // namespace simrip::testing
