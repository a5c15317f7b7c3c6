// SimRip — accepts connections and hands each to a session, within the connection cap.
#pragma once

#include <memory>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

#include "server/http_session.hpp"

namespace simrip {

//! The accept loop. Lives in its own pending handler, so it ends with the io_context.
class Listener : public std::enable_shared_from_this<Listener> {
 public:
  //! Takes a bound, listening acceptor.
  Listener(boost::asio::io_context& io, boost::asio::ip::tcp::acceptor acceptor,
           std::shared_ptr<SessionContext> context);

  //! Starts the accept loop; it keeps the listener alive until the io_context stops.
  void Run();

 private:
  void Accept();
  void OnAccept(const boost::system::error_code& error, boost::asio::ip::tcp::socket socket);

  boost::asio::io_context& io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer backoff_;  //!< pauses accepting after an error such as EMFILE
  std::shared_ptr<SessionContext> context_;
};

}  // namespace simrip
