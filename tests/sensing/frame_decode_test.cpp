// SimRip tests — decoding a real robot's PNG and JPEG frames, and refusing everything else.
#include "sensing/frame_decode.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "plant/head_camera.hpp"
#include "tabletop/scenario_registry.hpp"

namespace simrip::sensing {
namespace {

using Bytes = std::vector<unsigned char>;

const cv::Mat& PlantFrame() {
  static const cv::Mat frame = [] {
    auto scenario = MakeTabletopScenario("crowd", 1);
    HeadCamera camera({}, scenario->plant().config().arm, 1);
    return camera.Capture(scenario->plant(), 0).image;
  }();
  return frame;
}

Bytes Encode(const cv::Mat& image, const std::string& extension) {
  Bytes bytes;
  EXPECT_TRUE(cv::imencode(extension, image, bytes));
  return bytes;
}

void ExpectRefused(const Bytes& bytes, DecodeError::Code code, const std::string& says,
                   const DecodeLimits& limits = {}) {
  const auto decoded = DecodeFrame(std::span<const unsigned char>(bytes), limits);
  ASSERT_FALSE(decoded.has_value()) << "decoded a " << decoded->bgr.cols << "x" << decoded->bgr.rows << " image";
  EXPECT_EQ(decoded.error().code, code) << decoded.error().message;
  EXPECT_NE(decoded.error().message.find(says), std::string::npos) << decoded.error().message;
}

TEST(FrameDecodeTest, PngDecodesToTheVeryPixels) {
  const Bytes png = Encode(PlantFrame(), ".png");
  const auto decoded = DecodeFrame(std::span<const unsigned char>(png));
  ASSERT_TRUE(decoded.has_value()) << decoded.error().message;
  EXPECT_EQ(decoded->format, ImageFormat::kPng);
  EXPECT_EQ(decoded->bgr.type(), CV_8UC3);
  EXPECT_EQ(decoded->bgr.size(), cv::Size(640, 480));
  EXPECT_EQ(cv::norm(decoded->bgr, PlantFrame(), cv::NORM_INF), 0.0);
}

TEST(FrameDecodeTest, JpegDecodesCloseToThePixels) {
  const Bytes jpeg = Encode(PlantFrame(), ".jpg");
  const auto decoded = DecodeFrame(std::string_view(reinterpret_cast<const char*>(jpeg.data()), jpeg.size()));
  ASSERT_TRUE(decoded.has_value()) << decoded.error().message;
  EXPECT_EQ(decoded->format, ImageFormat::kJpeg);
  EXPECT_EQ(decoded->bgr.type(), CV_8UC3);
  EXPECT_EQ(decoded->bgr.size(), cv::Size(640, 480));
  // Lossy, and the sensor noise is what JPEG loses first: a few levels on average.
  EXPECT_LT(cv::norm(decoded->bgr, PlantFrame(), cv::NORM_L1) / (640.0 * 480 * 3), 6.0);
}

TEST(FrameDecodeTest, GreyPngBecomesBgr) {
  cv::Mat grey;
  cv::cvtColor(PlantFrame(), grey, cv::COLOR_BGR2GRAY);
  const auto decoded = DecodeFrame(std::span<const unsigned char>(Encode(grey, ".png")));
  ASSERT_TRUE(decoded.has_value()) << decoded.error().message;
  EXPECT_EQ(decoded->bgr.type(), CV_8UC3);
}

TEST(FrameDecodeTest, HeadersGiveTheSizeBeforeDecoding) {
  const cv::Mat odd(123, 457, CV_8UC3, cv::Scalar(10, 200, 30));
  for (const char* extension : {".png", ".jpg"}) {
    SCOPED_TRACE(extension);
    const Bytes bytes = Encode(odd, extension);
    const auto format = SniffFormat(bytes);
    ASSERT_TRUE(format.has_value());
    const auto size = HeaderSize(bytes, *format);
    ASSERT_TRUE(size.has_value()) << size.error().message;
    EXPECT_EQ(*size, cv::Size(457, 123));
  }
}

TEST(FrameDecodeTest, RefusesEmptyInput) {
  ExpectRefused({}, DecodeError::Code::kEmpty, "empty");
}

TEST(FrameDecodeTest, RefusesWhatIsNeitherPngNorJpeg) {
  const std::string gif = "GIF89a\x01\x00\x01\x00\x80\x00\x00";
  ExpectRefused(Bytes(gif.begin(), gif.end()), DecodeError::Code::kNotPngOrJpeg, "neither PNG nor JPEG");
  ExpectRefused(Encode(PlantFrame(), ".bmp"), DecodeError::Code::kNotPngOrJpeg, "neither PNG nor JPEG");
  const std::string text = "{\"t\": 1}";
  ExpectRefused(Bytes(text.begin(), text.end()), DecodeError::Code::kNotPngOrJpeg, "PNG or JPEG");
}

TEST(FrameDecodeTest, RefusesCorruptAndTruncatedFiles) {
  const Bytes png = Encode(PlantFrame(), ".png");
  const Bytes jpeg = Encode(PlantFrame(), ".jpg");
  // The magic alone, then garbage.
  Bytes fake(png.begin(), png.begin() + 8);
  fake.resize(200, 0x5A);
  ExpectRefused(fake, DecodeError::Code::kCorrupt, "IHDR");
  // A true header, its image data cut short.
  ExpectRefused(Bytes(png.begin(), png.begin() + static_cast<long>(png.size() / 2)), DecodeError::Code::kCorrupt,
                "does not decode");
  ExpectRefused(Bytes(jpeg.begin(), jpeg.begin() + static_cast<long>(jpeg.size() / 2)), DecodeError::Code::kCorrupt,
                "truncated");
  // Damaged in the middle of the PNG's compressed data: its checksums catch it.
  Bytes damaged = png;
  for (std::size_t i = damaged.size() / 3; i < damaged.size() / 3 + 64; ++i) damaged[i] ^= 0xFF;
  ExpectRefused(damaged, DecodeError::Code::kCorrupt, "does not decode");
  // JPEG magic with no frame header.
  ExpectRefused(Bytes{0xFF, 0xD8, 0xFF, 0xD9}, DecodeError::Code::kCorrupt, "SOF");
}

TEST(FrameDecodeTest, RefusesImagesOverTheLimitsBeforeDecoding) {
  const Bytes png = Encode(PlantFrame(), ".png");
  ExpectRefused(png, DecodeError::Code::kTooLarge, "640x480 pixels", DecodeLimits{.max_width = 320});
  ExpectRefused(Encode(PlantFrame(), ".jpg"), DecodeError::Code::kTooLarge, "over the limit",
                DecodeLimits{.max_height = 240});
  ExpectRefused(png, DecodeError::Code::kTooLarge, "bytes", DecodeLimits{.max_bytes = 1000});
  // A header that claims 100000 x 100000 pixels is refused from the header alone.
  Bytes bomb = png;
  for (int i = 0; i < 2; ++i) {
    const std::uint32_t side = 100000;
    const std::size_t at = 16 + 4 * static_cast<std::size_t>(i);
    bomb[at] = static_cast<unsigned char>(side >> 24);
    bomb[at + 1] = static_cast<unsigned char>(side >> 16);
    bomb[at + 2] = static_cast<unsigned char>(side >> 8);
    bomb[at + 3] = static_cast<unsigned char>(side);
  }
  ExpectRefused(bomb, DecodeError::Code::kTooLarge, "100000x100000");
}

TEST(FrameDecodeTest, ReasonsHaveStableNames) {
  EXPECT_EQ(DecodeErrorName(DecodeError::Code::kEmpty), "empty");
  EXPECT_EQ(DecodeErrorName(DecodeError::Code::kNotPngOrJpeg), "not_png_or_jpeg");
  EXPECT_EQ(DecodeErrorName(DecodeError::Code::kCorrupt), "corrupt");
  EXPECT_EQ(DecodeErrorName(DecodeError::Code::kTooLarge), "too_large");
  EXPECT_EQ(MediaType(ImageFormat::kPng), "image/png");
  EXPECT_EQ(MediaType(ImageFormat::kJpeg), "image/jpeg");
}

}  // namespace
}  // namespace simrip::sensing
