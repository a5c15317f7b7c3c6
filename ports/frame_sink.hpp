// SimRip — where POST /v1/frames hands a real robot's frame: the handler parses the request,
// a sink (the `simrip ingest --serve` command's) decodes and ingests it. Kept abstract so the
// server library needs neither the recorder nor image codecs, and the handler is tested with a fake.
#pragma once

#include <array>
#include <cstdint>
#include <expected>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "world/types.hpp"

namespace simrip {

//! One frame as the request gave it; the sink validates the values (count, finiteness, time).
struct FrameUpload {
  double t = 0.0;
  std::vector<double> joints;
  std::optional<std::vector<double>> forces;
  std::optional<double> gripper;
  std::string_view media_type;  //!< "image/png" or "image/jpeg", from Content-Type
  std::string_view body;        //!< the encoded image
};

//! The answer to an accepted frame.
struct FrameAccepted {
  double t = 0.0;        //!< the time of the state the frame's step produced (tick × dt)
  Tick tick = 0;         //!< the step the frame drove
  double frame_t = 0.0;  //!< the frame's own timestamp
  std::int64_t objects = 0;  //!< objects in the model after it
};

//! Why a frame was refused: an HTTP status, the API's error code and a message.
struct FrameRefusal {
  int status = 400;
  std::string code = "bad_request";
  std::string message;
};

//! For /v1/health: frames taken and refused, refusals by reason.
struct IngestTally {
  std::int64_t accepted = 0;
  std::int64_t rejected = 0;
  std::map<std::string, std::int64_t, std::less<>> rejected_by;
};

//! Implementations are thread-safe: sessions on several threads call them.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual std::expected<FrameAccepted, FrameRefusal> Accept(const FrameUpload& frame) = 0;
  //! Counts a frame the server refused before it reached Accept ("bad_parameter", "unauthorized",
  //! "payload_too_large", ...).
  virtual void CountRejected(std::string_view reason) = 0;
  virtual IngestTally Tally() const = 0;
};

}  // namespace simrip
