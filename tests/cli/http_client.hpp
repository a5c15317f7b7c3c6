// SimRip tests — a minimal HTTP/1.1 client for talking to a spawned `simrip` over loopback.
// Beast stays in http_client.cpp: it costs ~20 s of compile per translation unit.
#pragma once

#include <chrono>
#include <cstdint>
#include <expected>
#include <map>
#include <string>

namespace simrip::testing {

struct HttpReply {
  int status = 0;
  std::string body;
  std::map<std::string, std::string> headers;  //!< names lower-cased
  bool keep_alive = true;                      //!< false when the server said Connection: close
};

//! Sends `raw` (a whole request, as bytes) to 127.0.0.1:`port` on a fresh connection and reads
//! one response. Fails with a reason when no response came within `timeout` (each step is
//! bounded) or the connection ended first.
std::expected<HttpReply, std::string> HttpExchange(std::uint16_t port, const std::string& raw,
                                                   std::chrono::milliseconds timeout = std::chrono::seconds(5));

//! GET `target` ("/v1/health") on a fresh connection.
std::expected<HttpReply, std::string> HttpGet(std::uint16_t port, const std::string& target,
                                              std::chrono::milliseconds timeout = std::chrono::seconds(5));

}  // namespace simrip::testing
