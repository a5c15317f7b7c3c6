// SimRip — GET /v1/live: a WebSocket that streams each new committed world state at a rate.
// The second translation unit that includes Beast (its WebSocket part).
#include "server/live_session.hpp"

#include <array>
#include <deque>
#include <exception>
#include <optional>
#include <string>
#include <utility>

#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "server/json_views.hpp"
#include "server/query_string.hpp"

namespace simrip {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using boost::asio::ip::tcp;
using Clock = std::chrono::steady_clock;

//! Client messages are not part of the protocol; this only bounds what one may cost us.
constexpr std::size_t kClientMessageMax = 1024;

class LiveSession : public std::enable_shared_from_this<LiveSession> {
 public:
  LiveSession(tcp::socket socket, LiveOptions options, std::shared_ptr<const QueryService> episode,
              std::shared_ptr<SessionContext> context)
      : ws_(std::move(socket)),
        poll_(ws_.get_executor()),
        deadline_(ws_.get_executor()),
        period_(std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(1.0 / options.rate))),
        objects_only_(options.objects_only),
        episode_(std::move(episode)),
        context_(std::move(context)) {
    ++context_->open;
  }
  ~LiveSession() { --context_->open; }

  void Accept(http::request<http::string_body> upgrade) {
    upgrade_ = std::move(upgrade);
    // The WebSocket's own timers replace the TCP stream's; the handshake and the close get the
    // read timeout, and an idle client is fine: it only listens.
    beast::get_lowest_layer(ws_).expires_never();
    ws_.set_option(websocket::stream_base::timeout{context_->limits.read_timeout,
                                                   websocket::stream_base::none(), false});
    ws_.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& response) { response.set(http::field::server, "simrip"); }));
    ws_.read_message_max(kClientMessageMax);
    ws_.text(true);
    ws_.async_accept(upgrade_, [self = shared_from_this()](const beast::error_code& error) {
      if (error) return;  // a bad handshake: Beast has answered it, the socket goes with us
      self->Read();
      self->Poll();
    });
  }

 private:
  //! Keeps a read pending so Beast answers pings and the client's close; content is ignored.
  void Read() {
    ws_.async_read(incoming_, [self = shared_from_this()](const beast::error_code& error,
                                                          std::size_t) {
      if (error) return self->Stop();
      self->incoming_.clear();
      self->Read();
    });
  }

  void Poll() {
    // A stalled write is only noticed here, so the check cannot wait on the write itself.
    if (writing_ && Clock::now() - write_started_ > kLiveStallLimit) {
      return Drop("the client read nothing for 2 s");
    }
    bool recording = true;  // a Status that fails says nothing: keep polling
    try {
      // Status first: when it says recording ended, the state asked next is the last one.
      const QueryResult<EpisodeStatus> status = episode_->Status();
      recording = !status || status->recording;
      const QueryResult<WorldView> world = episode_->WorldAt(TimeSpec::Latest());
      if (world && (!last_tick_ || world->tick != *last_tick_)) {
        last_tick_ = world->tick;
        if (!Enqueue((objects_only_ ? ObjectsJson(*world) : WorldJson(*world)).dump())) return;
      }
    } catch (const std::exception& failure) {
      // As the handler turns a throwing store into a 500, the stream ends with 1011.
      spdlog::warn("live stream: {}", failure.what());
      return Close(websocket::close_code::internal_error, "the episode store failed");
    }
    if (!recording) {
      ending_ = true;
      if (!writing_) Close(websocket::close_code::normal, "recording ended");
      return;
    }
    poll_.expires_after(period_);
    poll_.async_wait([self = shared_from_this()](const beast::error_code& error) {
      if (!error && !self->closing_) self->Poll();
    });
  }

  //! Sends `message` now or after the ones queued; false when that dropped the client.
  bool Enqueue(std::string message) {
    if (!writing_) {
      Write(std::move(message));
      return true;
    }
    if (backlog_.size() >= kLiveBacklog) {
      Drop("the client fell " + std::to_string(kLiveBacklog + 1) + " states behind");
      return false;
    }
    backlog_.push_back(std::move(message));
    return true;
  }

  void Write(std::string message) {
    writing_ = true;
    write_started_ = Clock::now();
    outgoing_ = std::move(message);
    ws_.async_write(boost::asio::buffer(outgoing_),
                    [self = shared_from_this()](const beast::error_code& error, std::size_t) {
                      self->OnWrite(error);
                    });
  }

  void OnWrite(const beast::error_code& error) {
    writing_ = false;
    if (error) return Stop();
    if (closing_) return;  // the close frame was waiting for this write; it goes next
    if (!backlog_.empty()) {
      std::string next = std::move(backlog_.front());
      backlog_.pop_front();
      return Write(std::move(next));
    }
    if (ending_) Close(websocket::close_code::normal, "recording ended");
  }

  void Drop(const std::string& reason) {
    ++context_->live_dropped;
    spdlog::info("live stream dropped: {}", reason);
    Close(websocket::close_code::policy_error, reason);
  }

  //! Sends a close frame (after the write in flight, if any). A client that does not take it
  //! within the read timeout loses the connection all the same.
  void Close(websocket::close_code code, const std::string& reason) {
    if (closing_) return;
    closing_ = true;
    backlog_.clear();
    poll_.cancel();
    deadline_.expires_after(context_->limits.read_timeout);
    deadline_.async_wait([self = shared_from_this()](const beast::error_code& error) {
      if (!error) self->Stop();
    });
    ws_.async_close(websocket::close_reason(code, reason),
                    [self = shared_from_this()](const beast::error_code&) { self->Stop(); });
  }

  //! Ends everything pending; the session goes with the last handler.
  void Stop() {
    closing_ = true;
    poll_.cancel();
    deadline_.cancel();
    beast::get_lowest_layer(ws_).close();
  }

  websocket::stream<beast::tcp_stream> ws_;
  boost::asio::steady_timer poll_;      //!< the next look at the latest state
  boost::asio::steady_timer deadline_;  //!< bounds the close handshake
  const Clock::duration period_;
  const bool objects_only_;
  std::shared_ptr<const QueryService> episode_;  //!< the episode followed, held open
  std::shared_ptr<SessionContext> context_;
  http::request<http::string_body> upgrade_;  //!< alive until the handshake completes
  beast::flat_buffer incoming_;
  std::string outgoing_;              //!< the message being written
  std::deque<std::string> backlog_;   //!< at most kLiveBacklog messages behind it
  std::optional<Tick> last_tick_;     //!< the tick sent last
  Clock::time_point write_started_;
  bool writing_ = false;
  bool ending_ = false;   //!< recording ended: close once the last state is written
  bool closing_ = false;  //!< no more states; a close frame or the socket's end is on its way
};

}  // namespace

void StartLiveSession(tcp::socket socket, http::request<http::string_body> upgrade,
                      LiveOptions options, std::shared_ptr<const QueryService> episode,
                      std::shared_ptr<SessionContext> context) {
  std::make_shared<LiveSession>(std::move(socket), options, std::move(episode), std::move(context))
      ->Accept(std::move(upgrade));
}

}  // namespace simrip
