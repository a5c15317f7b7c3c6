// SimRip tests — one Chrome DevTools Protocol session with a page target, over a WebSocket:
// commands sent as JSON with ids, replies matched by id, event messages skipped.
// Beast stays in cdp_session.cpp: it costs ~20 s of compile per translation unit.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

namespace simrip::testing {

//! The path ("/devtools/page/ID") of the first page target chromium lists on its DevTools
//! port. Throws std::runtime_error when there is none.
std::string PageTargetPath(std::uint16_t devtools_port);

class CdpSession {
 public:
  //! Connects to `target_path` on 127.0.0.1:`port`. Throws std::runtime_error on failure.
  CdpSession(std::uint16_t port, const std::string& target_path);
  ~CdpSession();
  CdpSession(const CdpSession&) = delete;
  CdpSession& operator=(const CdpSession&) = delete;

  //! Sends `method` with `params` and answers the reply's result. Throws std::runtime_error on
  //! a protocol error, a lost connection or no reply within `timeout`.
  nlohmann::json Call(const std::string& method, const nlohmann::json& params = nlohmann::json::object(),
                      std::chrono::milliseconds timeout = std::chrono::seconds(15));

  //! Runtime.evaluate of `expression` in the page, awaiting a promise it gives, answered by
  //! value (null for undefined). Throws std::runtime_error when the expression throws.
  nlohmann::json Evaluate(const std::string& expression, std::chrono::milliseconds timeout = std::chrono::seconds(15));

 private:
  struct Connection;
  std::unique_ptr<Connection> connection_;
  long next_id_ = 1;
};

}  // namespace simrip::testing
