// SimRip — a real robot's camera frame from its encoded bytes: PNG or JPEG to a BGR image,
// with the format and the image size checked from the headers before anything is decoded, so
// a small hostile file cannot make the server allocate gigabytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <expected>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <opencv2/core.hpp>

namespace simrip::sensing {

enum class ImageFormat : std::uint8_t { kPng, kJpeg };

struct DecodeLimits {
  std::size_t max_bytes = 16 * 1024 * 1024;  //!< encoded size
  int max_width = 4096;                      //!< pixels, from the header, before decoding
  int max_height = 4096;
};

struct DecodeError {
  enum class Code : std::uint8_t {
    kEmpty,      //!< no bytes at all
    kNotPngOrJpeg,  //!< the magic bytes are neither PNG's nor JPEG's
    kCorrupt,    //!< the right magic, but the header or the data does not decode
    kTooLarge,   //!< more bytes, or more pixels, than the limits allow
  };
  Code code;
  std::string message;  //!< one line, says what was wrong and what is accepted
};

//! "empty", "not_png_or_jpeg", "corrupt", "too_large": the reasons ingest counts.
std::string_view DecodeErrorName(DecodeError::Code code);

//! "image/png" or "image/jpeg".
std::string_view MediaType(ImageFormat format);

//! The format the magic bytes announce, if PNG (89 50 4E 47 0D 0A 1A 0A) or JPEG (FF D8 FF).
std::optional<ImageFormat> SniffFormat(std::span<const unsigned char> bytes);

//! Width and height as the header states them: PNG's IHDR, or JPEG's first SOFn marker.
std::expected<cv::Size, DecodeError> HeaderSize(std::span<const unsigned char> bytes, ImageFormat format);

//! A decoded frame: CV_8UC3, BGR, whatever the file's colour type (grey and 16-bit PNGs are
//! converted as cv::IMREAD_COLOR converts them), and the format it came in.
struct DecodedFrame {
  cv::Mat bgr;
  ImageFormat format = ImageFormat::kPng;
};

//! Decodes PNG or JPEG `bytes` with cv::imdecode. Refuses empty input, other formats, files
//! or headers over `limits`, and data that does not decode (truncated, damaged).
std::expected<DecodedFrame, DecodeError> DecodeFrame(std::span<const unsigned char> bytes,
                                                     const DecodeLimits& limits = {});

//! The same for bytes held in a string (an HTTP body, a file read whole).
std::expected<DecodedFrame, DecodeError> DecodeFrame(std::string_view bytes, const DecodeLimits& limits = {});

}  // namespace simrip::sensing
