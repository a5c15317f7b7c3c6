// SimRip — the language client's HTTP connection: one kept-alive Beast stream, reconnected
// once when the server closed it between requests, every step bounded by a timeout.
#include "clients/language/api_client.hpp"

#include <chrono>
#include <stdexcept>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

namespace simrip::language {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

//! Long enough for the slowest command (a weighing at real time takes about 15 s).
constexpr auto kTimeout = std::chrono::seconds(120);
//! Answers larger than this are refused: a language client never needs them.
constexpr std::uint64_t kMaxBody = 64ull << 20;

ApiError Unreachable(const std::string& server, const std::string& what) {
  return ApiError{0, "unreachable", "cannot talk to the server at " + server + ": " + what};
}

}  // namespace

struct ApiClient::Connection {
  asio::io_context io;
  beast::tcp_stream stream{io};
  beast::flat_buffer buffer;
  bool open = false;

  //! Runs the posted operation to its end; false with `error` set when it failed or timed out.
  bool Run(beast::error_code& error) {
    io.restart();
    io.run();
    return !error;
  }
};

ApiClient::ApiClient(const std::string& server) : server_(server) {
  std::string rest = server;
  if (rest.starts_with("http://")) rest.erase(0, 7);
  else if (rest.find("://") != std::string::npos) {
    throw std::invalid_argument("the server URL must start with http:// (got " + server + ")");
  }
  while (!rest.empty() && rest.back() == '/') rest.pop_back();
  const std::size_t colon = rest.rfind(':');
  if (rest.empty() || rest.find('/') != std::string::npos) {
    throw std::invalid_argument("the server URL must be http://HOST:PORT (got " + server + ")");
  }
  host_ = colon == std::string::npos ? rest : rest.substr(0, colon);
  port_ = colon == std::string::npos ? "80" : rest.substr(colon + 1);
  if (host_.empty() || port_.empty() || port_.find_first_not_of("0123456789") != std::string::npos) {
    throw std::invalid_argument("the server URL must be http://HOST:PORT (got " + server + ")");
  }
  server_ = "http://" + rest;
}

ApiClient::~ApiClient() = default;

ApiResult<nlohmann::json> ApiClient::Get(const std::string& target) { return Exchange(false, target, {}); }

ApiResult<nlohmann::json> ApiClient::Post(const std::string& target, const nlohmann::json& body) {
  return Exchange(true, target, body.dump());
}

ApiResult<nlohmann::json> ApiClient::Exchange(bool post, const std::string& target, const std::string& body) {
  ++requests_;
  http::request<http::string_body> request{post ? http::verb::post : http::verb::get, target, 11};
  request.set(http::field::host, host_);
  request.set(http::field::accept, "application/json");
  request.keep_alive(true);
  if (post) {
    request.set(http::field::content_type, "application/json");
    request.body() = body;
    request.prepare_payload();
  }
  // A kept-alive connection the server has closed fails on first use: one fresh retry.
  for (int attempt = 0; attempt < 2; ++attempt) {
    const bool reused = connection_ && connection_->open;
    if (!reused) {
      connection_ = std::make_unique<Connection>();
      beast::error_code error;
      tcp::resolver resolver(connection_->io);
      const auto endpoints = resolver.resolve(host_, port_, error);
      if (error) return std::unexpected(Unreachable(server_, error.message()));
      connection_->stream.expires_after(kTimeout);
      connection_->stream.async_connect(endpoints, [&](beast::error_code e, const tcp::endpoint&) { error = e; });
      if (!connection_->Run(error)) return std::unexpected(Unreachable(server_, error.message()));
      connection_->open = true;
    }
    Connection& c = *connection_;
    beast::error_code error;
    c.stream.expires_after(kTimeout);
    http::async_write(c.stream, request, [&](beast::error_code e, std::size_t) { error = e; });
    http::response_parser<http::string_body> parser;
    parser.body_limit(kMaxBody);
    if (c.Run(error)) {
      c.stream.expires_after(kTimeout);
      http::async_read(c.stream, c.buffer, parser, [&](beast::error_code e, std::size_t) { error = e; });
      c.Run(error);
    }
    if (error) {
      c.open = false;
      if (reused && (error == http::error::end_of_stream || error == asio::error::connection_reset ||
                     error == asio::error::broken_pipe || error == asio::error::eof)) {
        continue;
      }
      return std::unexpected(Unreachable(server_, error.message()));
    }
    const http::response<http::string_body>& response = parser.get();
    if (!response.keep_alive()) c.open = false;
    nlohmann::json answer = nlohmann::json::parse(response.body(), nullptr, false);
    const int status = static_cast<int>(response.result_int());
    if (status >= 200 && status < 300) {
      if (answer.is_discarded()) return std::unexpected(ApiError{status, "bad_answer", "the server's answer to " + target + " is not JSON"});
      return answer;
    }
    ApiError failure{status, "http_" + std::to_string(status), "the server answered " + std::to_string(status) + " to " + target};
    if (answer.is_object() && answer.contains("error") && answer["error"].is_object()) {
      failure.code = answer["error"].value("code", failure.code);
      failure.message = answer["error"].value("message", failure.message);
    }
    return std::unexpected(failure);
  }
  return std::unexpected(Unreachable(server_, "the connection closed twice"));
}

}  // namespace simrip::language
