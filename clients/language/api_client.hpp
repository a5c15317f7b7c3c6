// SimRip — the language client's only way to the server: JSON over HTTP/1.1 on one kept-alive
// connection (Boost.Beast), so a grounding client proves the API is enough. Beast stays in
// api_client.cpp: it costs ~20 s of compile per translation unit.
#pragma once

#include <expected>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

namespace simrip::language {

//! What went wrong with a request: the server's error (status, code, message from its JSON
//! error body) or a transport failure (status 0, code "unreachable").
struct ApiError {
  int status = 0;
  std::string code;
  std::string message;
};

template <typename T>
using ApiResult = std::expected<T, ApiError>;

class ApiClient {
 public:
  //! `server` is "http://HOST:PORT" (a trailing slash is fine); throws std::invalid_argument
  //! naming what is wrong with it. Connects lazily.
  explicit ApiClient(const std::string& server);
  ~ApiClient();
  ApiClient(const ApiClient&) = delete;
  ApiClient& operator=(const ApiClient&) = delete;

  //! GET `target` ("/v1/objects?t=3"); the JSON body of a 2xx answer.
  ApiResult<nlohmann::json> Get(const std::string& target);
  //! POST `body` to `target`; the JSON body of a 2xx answer.
  ApiResult<nlohmann::json> Post(const std::string& target, const nlohmann::json& body);

  const std::string& server() const { return server_; }
  //! Requests sent so far: what an utterance costs in round trips.
  std::size_t requests() const { return requests_; }

 private:
  struct Connection;
  ApiResult<nlohmann::json> Exchange(bool post, const std::string& target, const std::string& body);

  std::string server_;
  std::string host_;
  std::string port_;
  std::unique_ptr<Connection> connection_;
  std::size_t requests_ = 0;
};

}  // namespace simrip::language
