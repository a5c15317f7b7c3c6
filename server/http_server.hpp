// SimRip — the HTTP server: a listener and sessions on an io_context run by a few threads.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <expected>
#include <memory>
#include <string>

#include "query/episode_catalog.hpp"
#include "server/handler.hpp"

namespace simrip {

struct HttpServerConfig {
  int threads = 2;  //!< io threads: they read, write and stream; the handler runs on the workers
  std::chrono::milliseconds read_timeout{15000};  //!< idle or slow peers are dropped after this
  std::size_t header_limit = 8 * 1024;            //!< request line + headers; over it: 431
  std::size_t body_limit = 1024 * 1024;           //!< over it: 413 payload_too_large
  std::size_t max_connections = 256;              //!< beyond it: 503 busy, then close
  //! Threads that run the handler, so a render or a robot command waiting seconds blocks no
  //! io thread.
  int workers = 4;
  //! Requests queued or running on the workers at once; beyond it a request gets 503 busy at
  //! once (the connection stays open) rather than a place in an unbounded queue. Each
  //! connection has at most one request in flight, so this caps concurrent slow requests.
  std::size_t max_queued = 128;
  HandlerOptions handler = {};  //!< the frame sink and token of a server that ingests; must outlive the server
};

//! Serves the API of a catalog of episodes, or of one QueryService, over HTTP/1.1 (keep-alive,
//! pipelining). The catalog or service must
//! outlive the server. Not copyable; Start once, Stop (or destroy) to end.
class HttpServer {
 public:
  explicit HttpServer(const EpisodeCatalog& catalog, HttpServerConfig config = {});
  explicit HttpServer(const QueryService& service, HttpServerConfig config = {});
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  //! Binds `address` (an IP such as "127.0.0.1") and `port` (0 picks a free one), then serves
  //! in the background. Answers the bound port, or why it could not bind.
  std::expected<std::uint16_t, std::string> Start(const std::string& address, std::uint16_t port);

  //! Stops accepting, drops open connections, waits for the handlers running on the workers
  //! (queued ones are dropped) and joins all threads. Idempotent.
  void Stop();

  //! Live streams (GET /v1/live) closed because their client did not keep up, since Start.
  std::size_t LiveDropped() const;

 private:
  struct Impl;
  std::unique_ptr<SingleEpisode> single_;  //!< the catalog of a server over one service
  const EpisodeCatalog& catalog_;
  HttpServerConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace simrip
