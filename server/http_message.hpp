// SimRip — the server's own request and response types, so Beast stays out of the handler.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace simrip {

//! What the handler needs from an HTTP request; the session copies it out of Beast's message.
struct Request {
  std::string method;  //!< "GET", "POST", ... as sent
  std::string target;  //!< origin-form: "/v1/objects/o3?t=12.5", still percent-encoded
  std::string body;
  std::string content_type = {};   //!< the Content-Type header, as sent ("" when absent)
  std::string authorization = {};  //!< the Authorization header, as sent ("" when absent)
};

//! What the handler answers; the session turns it into a Beast message.
struct Response {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;  //!< extra ones: Allow, Cache-Control
};

}  // namespace simrip
