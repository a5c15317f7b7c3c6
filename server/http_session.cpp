// SimRip — one HTTP connection: read a request, answer it, repeat while the peer keeps it alive.
// One of the two files that include Beast (it costs ~20 s of compile per translation unit).
#include "server/http_session.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include <boost/asio/post.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket/rfc6455.hpp>
#include <spdlog/spdlog.h>

#include "server/errors.hpp"
#include "server/handler.hpp"
#include "server/live_session.hpp"

namespace simrip {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
using boost::asio::ip::tcp;

//! After a final answer the session stops sending, then reads what the peer still sends
//! (an unread oversized body, say) for up to this long: closing with unread bytes makes the
//! kernel send RST, which can destroy our answer before the client reads it.
constexpr std::chrono::seconds kLingerTime{1};

http::response<http::string_body> ToBeast(const Response& response, unsigned version,
                                          bool keep_alive) {
  http::response<http::string_body> out{static_cast<http::status>(response.status), version};
  out.set(http::field::server, "simrip");
  out.set(http::field::content_type, response.content_type);
  for (const auto& [name, value] : response.headers) out.set(name, value);
  out.body() = response.body;
  out.keep_alive(keep_alive);
  out.prepare_payload();
  return out;
}

//! Shared by sessions and busy sessions: write one answer, then either go on or linger-close.
class Connection {
 public:
  explicit Connection(tcp::socket socket) : stream_(std::move(socket)) {}

 protected:
  //! Stops sending, drains the peer until it closes or kLingerTime passes, then closes.
  template <typename Self>
  void LingerClose(std::shared_ptr<Self> self) {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    stream_.expires_after(kLingerTime);
    Drain(std::move(self));
  }

  beast::tcp_stream stream_;

 private:
  template <typename Self>
  void Drain(std::shared_ptr<Self> self) {
    stream_.async_read_some(boost::asio::buffer(drain_),
                            [self](const beast::error_code& error, std::size_t) {
                              if (error) {
                                beast::error_code ignored;
                                self->stream_.socket().close(ignored);
                                return;
                              }
                              self->Drain(self);
                            });
  }

  std::array<char, 4096> drain_{};
};

class Session : public Connection, public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, std::shared_ptr<SessionContext> context)
      : Connection(std::move(socket)), context_(std::move(context)) {
    ++context_->open;
  }
  ~Session() { --context_->open; }

  void Read() {
    parser_.emplace();
    parser_->header_limit(static_cast<std::uint32_t>(context_->limits.header_limit));
    parser_->body_limit(context_->limits.body_limit);
    stream_.expires_after(context_->limits.read_timeout);
    http::async_read(stream_, buffer_, *parser_,
                     beast::bind_front_handler(&Session::OnRead, shared_from_this()));
  }

 private:
  void OnRead(const beast::error_code& error, std::size_t) {
    if (error) return OnReadError(error);
    http::request<http::string_body>& message = parser_->get();
    const unsigned version = message.version();
    const bool keep_alive = message.keep_alive();
    const std::string_view target(message.target().data(), message.target().size());
    // A WebSocket handshake for the live stream; anything else there is the handler's (426).
    const std::optional<EndpointMatch> match = EndpointsOf(context_->handler).Match(target.substr(0, target.find('?')));
    if (match && match->endpoint->websocket && message.method() == http::verb::get &&
        beast::websocket::is_upgrade(message)) {
      return OnLive(*match->endpoint);
    }
    if (context_->jobs.fetch_add(1) >= context_->workers.max_queued) {
      --context_->jobs;
      Response busy = ErrorResponse(
          503, "busy",
          "the server has " + std::to_string(context_->workers.max_queued) +
              " requests in progress, its limit; retry in a moment");
      busy.headers.emplace_back("Retry-After", "1");
      return Write(busy, version, keep_alive);
    }
    Request request{std::string(message.method_string()), std::string(target),
                    std::move(message.body()), std::string(message[http::field::content_type]),
                    std::string(message[http::field::authorization])};
    // The handler may wait seconds (a render, a robot command): it runs on a worker, and the
    // answer comes back to this connection's strand. Nothing else touches the session meanwhile,
    // as the next read starts only after the write.
    boost::asio::post(context_->workers.executor, [self = shared_from_this(),
                                                   request = std::move(request), version,
                                                   keep_alive] {
      Response response = Handle(request, self->context_->catalog, self->context_->handler);
      --self->context_->jobs;
      if (response.status >= 500) {
        spdlog::warn("{} {} -> {}: {}", request.method, request.target, response.status,
                     response.body);
      } else {
        spdlog::debug("{} {} -> {}", request.method, request.target, response.status);
      }
      boost::asio::post(self->stream_.get_executor(),
                        [self, response = std::move(response), version, keep_alive] {
                          self->Write(response, version, keep_alive);
                        });
    });
  }

  //! A WebSocket handshake to GET /v1/live hands the socket to a live session once its
  //! parameters pass.
  void OnLive(const Endpoint& live) {
    const http::request<http::string_body>& message = parser_->get();
    const std::string_view target(message.target().data(), message.target().size());
    const std::size_t mark = target.find('?');
    const QueryResult<LiveOptions> options =
        ParseLiveOptions(mark == std::string_view::npos ? "" : target.substr(mark + 1), ParamsOf(live));
    if (!options) {
      return Write(ErrorResponse(options.error()), message.version(), message.keep_alive());
    }
    QueryResult<std::shared_ptr<const QueryService>> episode = context_->catalog.Find(options->episode);
    if (!episode) return Write(ErrorResponse(episode.error()), message.version(), message.keep_alive());
    StartLiveSession(stream_.release_socket(), parser_->release(), *options, std::move(*episode), context_);
  }

  void OnReadError(const beast::error_code& error) {
    beast::error_code ignored;
    if (error == http::error::end_of_stream) {
      // The peer closed between requests: the normal end of a keep-alive connection.
      stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
      stream_.socket().close(ignored);
      return;
    }
    if (error == http::error::header_limit) {
      return Write(ErrorResponse(431, "header_too_large",
                                 "the request line and headers exceed " +
                                     std::to_string(context_->limits.header_limit) +
                                     " bytes; send shorter headers or a shorter URL"),
                   11, false);
    }
    if (error == http::error::body_limit) {
      // A frame too big to read is still a frame refused: /v1/health counts it.
      const std::string target(parser_->get().target());
      const std::optional<EndpointMatch> match = EndpointsOf(context_->handler).Match(target.substr(0, target.find('?')));
      if (match && match->endpoint->refused) match->endpoint->refused(context_->handler, "payload_too_large");
      return Write(ErrorResponse(413, "payload_too_large",
                                 "the request body exceeds " +
                                     std::to_string(context_->limits.body_limit) +
                                     " bytes; send a smaller body"),
                   11, false);
    }
    if (error.category() == http::make_error_code(http::error::bad_method).category() &&
        error != http::error::partial_message) {
      return Write(ErrorResponse(400, "bad_request",
                                 "malformed HTTP request (" + error.message() +
                                     "); send HTTP/1.1 such as 'GET /v1/health HTTP/1.1'"),
                   11, false);
    }
    // Timeout (the stream has closed the socket), reset, or the peer left mid-request: there
    // is nobody to answer.
    stream_.socket().close(ignored);
  }

  void Write(const Response& response, unsigned version, bool keep_alive) {
    response_ = ToBeast(response, version, keep_alive);
    stream_.expires_after(context_->limits.read_timeout);
    http::async_write(stream_, response_,
                      beast::bind_front_handler(&Session::OnWrite, shared_from_this()));
  }

  void OnWrite(const beast::error_code& error, std::size_t) {
    if (error) {
      beast::error_code ignored;
      stream_.socket().close(ignored);
      return;
    }
    // need_eof: the answer said Connection: close (or HTTP/1.0 without keep-alive).
    if (response_.need_eof()) return LingerClose(shared_from_this());
    // Pipelined requests already read sit in buffer_ and are parsed next, in order.
    Read();
  }

  std::shared_ptr<SessionContext> context_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;  //!< fresh per request
  http::response<http::string_body> response_;  //!< alive until async_write completes
};

class BusySession : public Connection, public std::enable_shared_from_this<BusySession> {
 public:
  BusySession(tcp::socket socket, std::shared_ptr<SessionContext> context)
      : Connection(std::move(socket)), context_(std::move(context)) {
    ++context_->refusing;
  }
  ~BusySession() { --context_->refusing; }

  //! Answers at once, without reading the request: the peer reads it after sending its own.
  void Refuse() {
    Response busy = ErrorResponse(503, "busy",
                                  "the server has " + std::to_string(context_->max_connections) +
                                      " connections open, its limit; retry in a moment");
    busy.headers.emplace_back("Retry-After", "1");
    response_ = ToBeast(busy, 11, false);
    stream_.expires_after(context_->limits.read_timeout);
    http::async_write(stream_, response_,
                      [self = shared_from_this()](const beast::error_code&, std::size_t) {
                        self->LingerClose(self);
                      });
  }

 private:
  std::shared_ptr<SessionContext> context_;
  http::response<http::string_body> response_;
};

}  // namespace

void StartSession(tcp::socket socket, std::shared_ptr<SessionContext> context) {
  std::make_shared<Session>(std::move(socket), std::move(context))->Read();
}

void StartBusySession(tcp::socket socket, std::shared_ptr<SessionContext> context) {
  std::make_shared<BusySession>(std::move(socket), std::move(context))->Refuse();
}

}  // namespace simrip
