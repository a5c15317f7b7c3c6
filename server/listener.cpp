// SimRip — accepts connections and hands each to a session, within the connection cap.
#include "server/listener.hpp"

#include <chrono>

#include <boost/asio/strand.hpp>
#include <spdlog/spdlog.h>

namespace simrip {

Listener::Listener(boost::asio::io_context& io, boost::asio::ip::tcp::acceptor acceptor,
                   std::shared_ptr<SessionContext> context)
    : io_(io), acceptor_(std::move(acceptor)), backoff_(io), context_(std::move(context)) {}

void Listener::Run() { Accept(); }

void Listener::Accept() {
  // Each connection gets its own strand: its handlers and its timer never run concurrently,
  // while different connections use all io threads.
  acceptor_.async_accept(
      boost::asio::make_strand(io_),
      [self = shared_from_this()](const boost::system::error_code& error, auto socket) {
        self->OnAccept(error, boost::asio::ip::tcp::socket(std::move(socket)));
      });
}

void Listener::OnAccept(const boost::system::error_code& error,
                        boost::asio::ip::tcp::socket socket) {
  if (error == boost::asio::error::operation_aborted) return;
  if (error) {
    // Out of descriptors or a similar transient failure: retrying at once would spin.
    spdlog::warn("accept failed: {}; retrying in 50 ms", error.message());
    backoff_.expires_after(std::chrono::milliseconds(50));
    backoff_.async_wait([self = shared_from_this()](const boost::system::error_code& wait_error) {
      if (!wait_error) self->Accept();
    });
    return;
  }
  // Only this loop starts sessions, one at a time, so check-then-start cannot exceed the caps.
  if (context_->open.load() < context_->max_connections) {
    StartSession(std::move(socket), context_);
  } else if (context_->refusing.load() < context_->max_connections) {
    StartBusySession(std::move(socket), context_);
  } else {
    // Even the refusals are at their cap: drop the connection without a word.
    boost::system::error_code ignored;
    socket.close(ignored);
  }
  Accept();
}

}  // namespace simrip
