// SimRip — the HTTP server: a listener and sessions on an io_context run by a few threads.
#include "server/http_server.hpp"

#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/thread_pool.hpp>
#include <spdlog/spdlog.h>

#include "server/http_session.hpp"
#include "server/listener.hpp"

namespace simrip {

// Declared before the pool, the io_context is destroyed after it: jobs the pool drops hold
// sessions, whose sockets belong to the io_context.
struct HttpServer::Impl {
  explicit Impl(int workers) : pool(static_cast<std::size_t>(workers)) {}

  boost::asio::io_context io;
  boost::asio::thread_pool pool;  //!< runs the handler
  std::shared_ptr<SessionContext> context;
  std::vector<std::thread> threads;
};

HttpServer::HttpServer(const EpisodeCatalog& catalog, HttpServerConfig config)
    : catalog_(catalog), config_(config) {}

HttpServer::HttpServer(const QueryService& service, HttpServerConfig config)
    : single_(std::make_unique<SingleEpisode>(service)), catalog_(*single_), config_(config) {}

HttpServer::~HttpServer() { Stop(); }

std::expected<std::uint16_t, std::string> HttpServer::Start(const std::string& address,
                                                            std::uint16_t port) {
  using boost::asio::ip::tcp;
  if (impl_) return std::unexpected("the server is already started");
  if (config_.threads < 1 || config_.max_connections < 1 || config_.workers < 1 ||
      config_.max_queued < 1) {
    return std::unexpected(
        "the server needs at least 1 thread, 1 connection, 1 worker and 1 queued request");
  }
  boost::system::error_code error;
  const boost::asio::ip::address ip = boost::asio::ip::make_address(address, error);
  if (error) {
    return std::unexpected("bind address '" + address +
                           "' is not an IP address; use one such as 127.0.0.1");
  }
  auto impl = std::make_unique<Impl>(config_.workers);
  tcp::acceptor acceptor(impl->io);
  const tcp::endpoint endpoint(ip, port);
  const auto fail = [&](const char* what) {
    return std::unexpected("cannot " + std::string(what) + " " + address + ":" +
                           std::to_string(port) + ": " + error.message());
  };
  if (acceptor.open(endpoint.protocol(), error)) return fail("open a socket for");
  // A restarted server must be able to bind while old connections sit in TIME_WAIT.
  if (acceptor.set_option(tcp::acceptor::reuse_address(true), error)) return fail("configure");
  if (acceptor.bind(endpoint, error)) return fail("bind");
  if (acceptor.listen(tcp::socket::max_listen_connections, error)) return fail("listen on");
  const std::uint16_t bound = acceptor.local_endpoint(error).port();
  if (error) return fail("read the bound port of");

  impl->context = std::make_shared<SessionContext>(
      catalog_,
      SessionLimits{config_.read_timeout, config_.header_limit, config_.body_limit},
      config_.max_connections, WorkerPool{impl->pool.get_executor(), config_.max_queued},
      config_.handler);
  std::make_shared<Listener>(impl->io, std::move(acceptor), impl->context)->Run();
  for (int i = 0; i < config_.threads; ++i) {
    impl->threads.emplace_back([io = &impl->io] {
      // A handler that throws must not take the whole server down with its thread.
      while (true) {
        try {
          io->run();
          return;
        } catch (const std::exception& failure) {
          spdlog::error("http io thread: {}", failure.what());
        }
      }
    });
  }
  impl_ = std::move(impl);
  return bound;
}

void HttpServer::Stop() {
  if (!impl_) return;
  impl_->io.stop();
  for (std::thread& thread : impl_->threads) thread.join();
  // A running handler finishes (its answer is posted to the stopped io_context, never sent);
  // queued ones are dropped unrun.
  impl_->pool.stop();
  impl_->pool.join();
  // Destroying the pool, then the io_context, destroys the pending handlers, and with them the
  // listener and every session, closing their sockets; all threads are joined, so nothing
  // races it.
  impl_.reset();
}

std::size_t HttpServer::LiveDropped() const {
  return impl_ ? impl_->context->live_dropped.load() : 0;
}

}  // namespace simrip
