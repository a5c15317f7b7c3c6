// SimRip — GET /v1/live: a WebSocket that streams each new committed world state at a rate.
// It only reads the QueryService, so a slow client can slow nothing but its own stream.
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <string_view>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/http/message.hpp>
#include <boost/beast/http/string_body.hpp>

#include "query/query_service.hpp"
#include "server/live_options.hpp"
#include "server/http_session.hpp"

namespace simrip {

//! Messages waiting behind the one being written; a new state finding it full drops the client.
inline constexpr std::size_t kLiveBacklog = 4;
//! A write pending longer than this drops the client at the next poll.
inline constexpr std::chrono::seconds kLiveStallLimit{2};

//! Answers the WebSocket handshake `upgrade` on `socket`, then sends every new tick of
//! `episode`'s latest state as one JSON text message (WorldJson, or ObjectsJson with
//! objects_only), until the episode stops recording (close 1000 "recording ended" after the last
//! tick), the client leaves, or the client falls behind (close 1008 with a reason, counted in
//! context->live_dropped). Counts itself in context->open.
void StartLiveSession(boost::asio::ip::tcp::socket socket,
                      boost::beast::http::request<boost::beast::http::string_body> upgrade,
                      LiveOptions options, std::shared_ptr<const QueryService> episode,
                      std::shared_ptr<SessionContext> context);

}  // namespace simrip
