// SimRip — one HTTP connection: read a request, answer it, repeat while the peer keeps it alive.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <memory>
#include <utility>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/thread_pool.hpp>

#include "query/episode_catalog.hpp"
#include "server/handler.hpp"

namespace simrip {

//! Per-connection limits, from HttpServerConfig.
struct SessionLimits {
  std::chrono::milliseconds read_timeout;  //!< per read and per write; idle peers are dropped
  std::size_t header_limit;                //!< bytes of request line + headers (431 beyond)
  std::size_t body_limit;                  //!< bytes of body (413 beyond)
};

//! Where handlers run: a thread pool owned by the server, and the cap on its jobs.
struct WorkerPool {
  boost::asio::thread_pool::executor_type executor;  //!< the server stops it before the io
  std::size_t max_queued;                            //!< jobs queued or running; beyond: 503
};

//! What all sessions of one server share. Each session holds a shared_ptr, so it outlives them.
struct SessionContext {
  SessionContext(const EpisodeCatalog& catalog, SessionLimits limits, std::size_t max_connections,
                 WorkerPool workers, HandlerOptions handler = {})
      : catalog(catalog), limits(limits), max_connections(max_connections), workers(workers),
        handler(std::move(handler)) {}

  const EpisodeCatalog& catalog;      //!< answers every request; must outlive the server
  const SessionLimits limits;
  const std::size_t max_connections;  //!< cap on open sessions, and separately on refusals
  const WorkerPool workers;
  const HandlerOptions handler;       //!< the write side, when the server takes frames
  std::atomic<std::size_t> open{0};     //!< sessions serving requests or streams
  std::atomic<std::size_t> refusing{0}; //!< sessions answering 503 busy
  std::atomic<std::size_t> jobs{0};     //!< requests queued or running on the workers
  std::atomic<std::size_t> live_dropped{0};  //!< live streams closed for a client too slow
};

//! Serves `socket` until the peer closes, a limit is hit or it idles past the read timeout.
//! Counts itself in context->open for its whole life.
void StartSession(boost::asio::ip::tcp::socket socket, std::shared_ptr<SessionContext> context);

//! Answers 503 busy on `socket` and closes it; counts itself in context->refusing meanwhile.
void StartBusySession(boost::asio::ip::tcp::socket socket,
                      std::shared_ptr<SessionContext> context);

}  // namespace simrip
