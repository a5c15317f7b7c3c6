#include "sensing/frame_decode.hpp"

#include <array>
#include <vector>

#include <opencv2/imgcodecs.hpp>

namespace simrip::sensing {
namespace {

constexpr std::array<unsigned char, 8> kPngMagic{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

std::unexpected<DecodeError> Fail(DecodeError::Code code, std::string message) {
  return std::unexpected(DecodeError{code, std::move(message)});
}

std::uint32_t BigEndian(std::span<const unsigned char> bytes, std::size_t at, int count) {
  std::uint32_t value = 0;
  for (int i = 0; i < count; ++i) value = (value << 8) | bytes[at + static_cast<std::size_t>(i)];
  return value;
}

std::expected<cv::Size, DecodeError> PngSize(std::span<const unsigned char> bytes) {
  // Signature, then the IHDR chunk first of all: length 13, "IHDR", width, height (big-endian).
  if (bytes.size() < 8 + 8 + 8 || BigEndian(bytes, 8, 4) != 13 || bytes[12] != 'I' || bytes[13] != 'H' ||
      bytes[14] != 'D' || bytes[15] != 'R') {
    return Fail(DecodeError::Code::kCorrupt, "the PNG has no IHDR header after its signature; the file is damaged or truncated");
  }
  const std::uint32_t width = BigEndian(bytes, 16, 4);
  const std::uint32_t height = BigEndian(bytes, 20, 4);
  if (width == 0 || height == 0 || width > 0x7fffffffu || height > 0x7fffffffu) {
    return Fail(DecodeError::Code::kCorrupt, "the PNG header gives an impossible size " + std::to_string(width) + "x" +
                                                 std::to_string(height));
  }
  return cv::Size(static_cast<int>(width), static_cast<int>(height));
}

bool IsStartOfFrame(unsigned char marker) {
  // SOF0..SOF15, less DHT (C4), JPG (C8) and DAC (CC), which share the range.
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

std::expected<cv::Size, DecodeError> JpegSize(std::span<const unsigned char> bytes) {
  std::size_t at = 2;  // past SOI
  while (at + 1 < bytes.size()) {
    if (bytes[at] != 0xFF) break;
    const unsigned char marker = bytes[at + 1];
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) {  // no length field
      at += 2;
      continue;
    }
    if (marker == 0xD9 || marker == 0xDA) break;  // end of image or start of scan before any SOF
    if (at + 4 > bytes.size()) break;
    const std::size_t length = BigEndian(bytes, at + 2, 2);
    if (length < 2) break;
    if (IsStartOfFrame(marker)) {
      if (length < 7 || at + 9 > bytes.size()) break;
      const int height = static_cast<int>(BigEndian(bytes, at + 5, 2));
      const int width = static_cast<int>(BigEndian(bytes, at + 7, 2));
      if (width == 0 || height == 0) break;
      return cv::Size(width, height);
    }
    at += 2 + length;
  }
  return Fail(DecodeError::Code::kCorrupt,
              "the JPEG has no readable frame header (SOF) before its image data; the file is damaged or truncated");
}

//! The JPEG ends with EOI (FF D9), allowing trailing zero padding as some cameras write.
bool EndsWithEoi(std::span<const unsigned char> bytes) {
  std::size_t end = bytes.size();
  while (end > 0 && bytes[end - 1] == 0x00) --end;
  return end >= 4 && bytes[end - 2] == 0xFF && bytes[end - 1] == 0xD9;
}

}  // namespace

std::string_view DecodeErrorName(DecodeError::Code code) {
  switch (code) {
    case DecodeError::Code::kEmpty: return "empty";
    case DecodeError::Code::kNotPngOrJpeg: return "not_png_or_jpeg";
    case DecodeError::Code::kCorrupt: return "corrupt";
    case DecodeError::Code::kTooLarge: return "too_large";
  }
  return "corrupt";
}

std::string_view MediaType(ImageFormat format) {
  return format == ImageFormat::kPng ? "image/png" : "image/jpeg";
}

std::optional<ImageFormat> SniffFormat(std::span<const unsigned char> bytes) {
  if (bytes.size() >= kPngMagic.size() && std::equal(kPngMagic.begin(), kPngMagic.end(), bytes.begin())) {
    return ImageFormat::kPng;
  }
  if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) return ImageFormat::kJpeg;
  return std::nullopt;
}

std::expected<cv::Size, DecodeError> HeaderSize(std::span<const unsigned char> bytes, ImageFormat format) {
  return format == ImageFormat::kPng ? PngSize(bytes) : JpegSize(bytes);
}

std::expected<DecodedFrame, DecodeError> DecodeFrame(std::span<const unsigned char> bytes, const DecodeLimits& limits) {
  if (bytes.empty()) return Fail(DecodeError::Code::kEmpty, "the frame is empty; send the bytes of a PNG or JPEG image");
  if (bytes.size() > limits.max_bytes) {
    return Fail(DecodeError::Code::kTooLarge, "the frame is " + std::to_string(bytes.size()) + " bytes, over the limit of " +
                                                  std::to_string(limits.max_bytes));
  }
  const std::optional<ImageFormat> format = SniffFormat(bytes);
  if (!format) {
    return Fail(DecodeError::Code::kNotPngOrJpeg,
                "the frame is neither PNG nor JPEG (its first bytes are not their magic numbers); send a PNG or JPEG image");
  }
  if (*format == ImageFormat::kJpeg && !EndsWithEoi(bytes)) {
    // libjpeg fills a truncated scan with grey and only warns: refuse it here instead.
    return Fail(DecodeError::Code::kCorrupt, "the JPEG does not end with its end-of-image marker; the file is truncated");
  }
  const auto size = HeaderSize(bytes, *format);
  if (!size) return std::unexpected(size.error());
  if (size->width > limits.max_width || size->height > limits.max_height) {
    return Fail(DecodeError::Code::kTooLarge, "the image is " + std::to_string(size->width) + "x" +
                                                  std::to_string(size->height) + " pixels, over the limit of " +
                                                  std::to_string(limits.max_width) + "x" +
                                                  std::to_string(limits.max_height));
  }
  // imdecode reads from a Mat header over the caller's bytes: no copy.
  const cv::Mat encoded(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<unsigned char*>(bytes.data()));
  DecodedFrame frame;
  frame.format = *format;
  try {
    frame.bgr = cv::imdecode(encoded, cv::IMREAD_COLOR);
  } catch (const cv::Exception& error) {
    return Fail(DecodeError::Code::kCorrupt, std::string(MediaType(*format)) + " data does not decode: " + error.msg);
  }
  if (frame.bgr.empty()) {
    return Fail(DecodeError::Code::kCorrupt, std::string(MediaType(*format)) +
                                                 " data does not decode; the file is damaged or truncated");
  }
  if (frame.bgr.size() != *size || frame.bgr.type() != CV_8UC3) {
    return Fail(DecodeError::Code::kCorrupt, "the decoded image does not match its header's size");
  }
  return frame;
}

std::expected<DecodedFrame, DecodeError> DecodeFrame(std::string_view bytes, const DecodeLimits& limits) {
  return DecodeFrame(std::span(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()), limits);
}

}  // namespace simrip::sensing
