// SimRip tests — `simrip ingest` from outside: a manifest of the simulated tabletop's frames
// (PNG and JPEG) into an episode, bad lines reported and skipped, a calibrated camera with
// epoch timestamps, and live ingest over HTTP (POST /v1/frames) while the same server answers
// queries.
#include <opencv2/imgproc.hpp>

#include "recorder/ingest_source.hpp"
#include "tests/cli/cli_support.hpp"
#include "tests/recorder/ingest_frames.hpp"

namespace simrip {
namespace {

using namespace cli_testing;  // NOLINT: the shared helpers of these tests

constexpr Tick kTicks = 201;  // 21 frames, the last at tick 201

const testing::PlantFrames& Frames() {
  static const testing::PlantFrames frames = testing::CapturePlantFrames("crowd", 1, kTicks);
  return frames;
}

std::string Bytes(const cv::Mat& bgr, const std::string& extension) {
  const auto bytes = testing::Encode(bgr, extension);
  return std::string(bytes.begin(), bytes.end());
}

json LineFor(const testing::PlantFrame& frame, const std::string& image) {
  return json{{"image", image}, {"t", frame.t}, {"joints", frame.joints}, {"forces", frame.forces}, {"gripper", frame.gripper}};
}

//! A folder of frames and a manifest over them, removed afterwards.
class IngestFolder {
 public:
  IngestFolder() {
    static int counter = 0;
    folder_ = std::filesystem::temp_directory_path() /
              ("simrip-ingest-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(folder_ / "frames");
  }
  ~IngestFolder() { std::filesystem::remove_all(folder_); }

  //! Writes frame `i` as frames/NNN.png (or .jpg) and answers its path relative to the folder.
  std::string WriteFrame(std::size_t i, const std::string& extension) {
    const std::string name = "frames/" + std::to_string(i) + extension;
    WriteFile(folder_ / name, Bytes(Frames().frames[i].bgr, extension));
    return name;
  }
  std::filesystem::path Manifest(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) text += line + "\n";
    WriteFile(folder_ / "manifest.jsonl", text);
    return folder_ / "manifest.jsonl";
  }
  const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path folder_;
};

std::size_t ObjectCount(const std::filesystem::path& db) {
  auto queries = EpisodeQueries::Open(db);
  if (!queries) throw std::runtime_error(queries.error().message);
  const auto world = (*queries)->WorldAt(TimeSpec::Latest());
  if (!world) throw std::runtime_error(world.error().message);
  return world->objects.size();
}

TEST(CliIngestTest, AManifestOfPngAndJpegFramesBecomesAFinishedEpisode) {
  IngestFolder folder;
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < Frames().frames.size(); ++i) {
    lines.push_back(LineFor(Frames().frames[i], folder.WriteFrame(i, i % 2 == 0 ? ".png" : ".jpg")).dump());
  }
  // One absolute path, and a line without forces and gripper (held from the frame before).
  json last = LineFor(Frames().frames.back(), (folder.folder() / folder.WriteFrame(Frames().frames.size() - 1, ".png")).string());
  last.erase("forces");
  last.erase("gripper");
  lines.back() = last.dump();
  TempEpisodePath db("cli-ingest");
  const ChildExit done = testing::Run(Simrip({"ingest", "--manifest", folder.Manifest(lines).string(), "--out", db.path()}),
                                      milliseconds(60000));
  ASSERT_FALSE(done.timed_out);
  EXPECT_EQ(done.code, 0) << done.err;
  EXPECT_EQ(done.err, "");
  EXPECT_NE(done.out.find("21 frames ingested, 0 rejected"), std::string::npos) << done.out;
  const auto reader = OpenReader(db.path());
  EXPECT_TRUE(reader->Finished());
  EXPECT_EQ(reader->LatestTick(), kTicks);
  EXPECT_EQ(reader->meta().scenario, "ingest");
  EXPECT_GE(ObjectCount(db.path()), 10u);
}

TEST(CliIngestTest, BadLinesAreReportedByNumberAndSkippedAndTheEpisodeStaysIntact) {
  IngestFolder folder;
  const auto& frames = Frames().frames;
  json six = LineFor(frames[2], folder.WriteFrame(2, ".png"));
  six["joints"] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  WriteFile(folder.folder() / "frames/corrupt.png", Bytes(frames[3].bgr, ".png").substr(0, 5000));
  WriteFile(folder.folder() / "frames/notes.txt", "not an image at all");
  json typo = LineFor(frames[3], "frames/3.png");
  typo["gripers"] = 0.5;
  const std::vector<std::string> lines = {
      LineFor(frames[0], folder.WriteFrame(0, ".png")).dump(),     // 1 good
      "{\"image\": \"frames/1.png\", \"t\": 0.1,",                  // 2 not JSON
      json{{"image", "frames/1.png"}, {"t", 0.1}}.dump(),           // 3 no joints
      six.dump(),                                                    // 4 six joints
      LineFor(frames[1], "frames/missing.png").dump(),               // 5 no such file
      LineFor(frames[1], "frames/corrupt.png").dump(),               // 6 truncated PNG
      LineFor(frames[1], "frames/notes.txt").dump(),                 // 7 not an image
      typo.dump(),                                                   // 8 unknown field
      "",                                                            // 9 blank: skipped silently
      LineFor(frames[1], folder.WriteFrame(1, ".png")).dump(),     // 10 good
      LineFor(frames[0], "frames/0.png").dump(),                     // 11 time goes back
      LineFor(frames[3], folder.WriteFrame(3, ".png")).dump(),     // 12 good
  };
  const std::filesystem::path manifest = folder.Manifest(lines);
  TempEpisodePath db("cli-ingest-bad");
  const ChildExit done = testing::Run(Simrip({"ingest", "--manifest", manifest.string(), "--out", db.path()}),
                                      milliseconds(60000));
  ASSERT_FALSE(done.timed_out);
  EXPECT_EQ(done.code, 1) << done.err;
  for (int line : {2, 3, 4, 5, 6, 7, 8, 11}) {
    EXPECT_NE(done.err.find(manifest.string() + ":" + std::to_string(line) + ": "), std::string::npos)
        << "line " << line << " not reported: " << done.err;
  }
  // One line per bad frame (libpng may add its own complaint about the truncated file).
  std::size_t reported = 0;
  for (std::size_t at = 0; (at = done.err.find("simrip ingest: ", at)) != std::string::npos; ++at) ++reported;
  EXPECT_EQ(reported, 8u) << done.err;
  EXPECT_NE(done.err.find("joints has 6 values"), std::string::npos) << done.err;
  EXPECT_NE(done.err.find("gripers"), std::string::npos) << done.err;
  EXPECT_NE(done.err.find("neither PNG nor JPEG"), std::string::npos) << done.err;
  EXPECT_NE(done.out.find("3 frames ingested, 8 rejected"), std::string::npos) << done.out;
  const auto reader = OpenReader(db.path());
  EXPECT_TRUE(reader->Finished());
  EXPECT_EQ(reader->LatestTick(), frames[3].tick);
  EXPECT_EQ(reader->Inputs(1, frames[3].tick).size(), static_cast<std::size_t>(frames[3].tick));
}

TEST(CliIngestTest, ACalibratedCameraWithEpochTimestampsBecomesAnEpisodeFromT0) {
  IngestFolder folder;
  // Frames twice the size, a calibration in OpenCV's file format for the 640x480 lens, and
  // times in seconds since the epoch.
  constexpr double kT0 = 1766660000.5;
  const render::Intrinsics k = DefaultHeadIntrinsics();
  const std::filesystem::path calibration = folder.folder() / "camera.yaml";
  {
    cv::FileStorage file(calibration.string(), cv::FileStorage::WRITE);
    file << "image_width" << k.width << "image_height" << k.height << "camera_matrix"
         << cv::Mat(cv::Matx33d(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1)) << "distortion_coefficients"
         << cv::Mat::zeros(1, 5, CV_64F);
  }
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < Frames().frames.size(); ++i) {
    cv::Mat large;
    cv::resize(Frames().frames[i].bgr, large, {1280, 960});
    const std::string name = "frames/" + std::to_string(i) + ".png";
    WriteFile(folder.folder() / name, Bytes(large, ".png"));
    json line = LineFor(Frames().frames[i], name);
    line["t"] = kT0 + Frames().frames[i].t;
    lines.push_back(line.dump());
  }
  const auto manifest = folder.Manifest(lines);
  TempEpisodePath db("cli-ingest-calibrated");
  const ChildExit done = testing::Run(Simrip({"ingest", "--manifest", manifest.string(), "--out", db.path(),
                                              "--calibration", calibration.string(), "--t0", "1766660000.5"}),
                                      milliseconds(60000));
  ASSERT_FALSE(done.timed_out);
  EXPECT_EQ(done.code, 0) << done.err;
  EXPECT_NE(done.out.find("21 frames ingested, 0 rejected"), std::string::npos) << done.out;
  EXPECT_EQ(OpenReader(db.path())->LatestTick(), kTicks);
  EXPECT_GE(ObjectCount(db.path()), 10u);

  // A calibration that cannot be used: one line naming the key, and no episode.
  WriteFile(folder.folder() / "bad.yaml", "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n");
  TempEpisodePath none("cli-ingest-uncalibrated");
  const ChildExit bad = testing::Run(
      Simrip({"ingest", "--manifest", manifest.string(), "--out", none.path(), "--calibration",
              (folder.folder() / "bad.yaml").string()}));
  EXPECT_EQ(bad.code, 1);
  ExpectOneLineNaming(bad.err, "camera_matrix");
  EXPECT_FALSE(std::filesystem::exists(none.path()));
}

TEST(CliIngestTest, BadUsageExitsTwoAndAnExistingEpisodeIsLeftAlone) {
  TempEpisodePath db("cli-ingest-usage");
  EXPECT_EQ(testing::Run(Simrip({"ingest", "--out", db.path()})).code, 2);
  EXPECT_EQ(testing::Run(Simrip({"ingest", "--serve", "--manifest", "m.jsonl", "--out", db.path()})).code, 2);
  EXPECT_EQ(testing::Run(Simrip({"ingest", "--manifest", "m.jsonl"})).code, 2);
  const ChildExit open = testing::Run(Simrip({"ingest", "--serve", "--bind", "0.0.0.0", "--port", "0", "--out", db.path()}));
  EXPECT_EQ(open.code, 2);
  ExpectOneLineNaming(open.err, "--token");
  EXPECT_FALSE(std::filesystem::exists(db.path()));

  IngestFolder folder;
  const auto manifest = folder.Manifest({LineFor(Frames().frames[0], folder.WriteFrame(0, ".png")).dump()});
  WriteFile(db.path(), "precious");
  const ChildExit exists = testing::Run(Simrip({"ingest", "--manifest", manifest.string(), "--out", db.path()}));
  EXPECT_EQ(exists.code, 1);
  ExpectOneLineNaming(exists.err, db.path().string());
  ExpectUntouched(db.path(), "precious");
}

// --- over HTTP ----------------------------------------------------------------------------

class CliIngestServeTest : public ::testing::Test {
 protected:
  void Start(std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"ingest", "--serve", "--port", "0", "--out", db_.path()};
    args.insert(args.end(), extra.begin(), extra.end());
    child_ = std::make_unique<ChildProcess>(Simrip(args));
    const std::optional<std::string> first = child_->ReadLine(kStartTimeout);
    ASSERT_TRUE(first.has_value()) << "no listening line; " << child_->Wait(kExitTimeout).err;
    const auto port = ListeningPort(*first);
    ASSERT_TRUE(port.has_value()) << *first;
    port_ = *port;
  }

  static std::string Csv(const std::array<double, kArmJoints>& values) {
    std::string text;
    for (double v : values) {
      if (!text.empty()) text += ',';
      text += json(v).dump();
    }
    return text;
  }

  testing::HttpReply Post(const std::string& target, const std::string& body, const std::string& type = "image/png",
                          const std::string& extra_headers = "") {
    const std::string raw = "POST " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: " + type +
                            "\r\nContent-Length: " + std::to_string(body.size()) + "\r\n" + extra_headers +
                            "Connection: close\r\n\r\n" + body;
    auto reply = testing::HttpExchange(port_, raw, std::chrono::seconds(20));
    if (!reply) throw std::runtime_error(reply.error());
    return *reply;
  }

  testing::HttpReply PostFrame(const testing::PlantFrame& frame, const std::string& extension = ".png",
                               const std::string& extra_headers = "") {
    const std::string target = "/v1/frames?t=" + json(frame.t).dump() + "&joints=" + Csv(frame.joints) +
                               "&forces=" + Csv(frame.forces) + "&gripper=" + json(frame.gripper).dump();
    return Post(target, Bytes(frame.bgr, extension), extension == ".png" ? "image/png" : "image/jpeg", extra_headers);
  }

  json Health() { return JsonOf(testing::HttpGet(port_, "/v1/health").value()); }

  TempEpisodePath db_{"cli-ingest-serve"};
  std::unique_ptr<ChildProcess> child_;
  std::uint16_t port_ = 0;
};

TEST_F(CliIngestServeTest, PostedFramesAreAnsweredByTheSameServer) {
  ASSERT_NO_FATAL_FAILURE(Start());
  const auto& frames = Frames().frames;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto reply = PostFrame(frames[i], i == 5 ? ".jpg" : ".png");
    ASSERT_EQ(reply.status, 200) << reply.body;
    const json answer = JsonOf(reply);
    EXPECT_EQ(answer["accepted"], true);
    EXPECT_EQ(answer["tick"], frames[i].tick);
    EXPECT_EQ(answer["frame_t"], frames[i].t);
    EXPECT_DOUBLE_EQ(answer["t"].get<double>(), static_cast<double>(frames[i].tick) * 0.01);
  }
  // Answerable at once: the server commits every tick while it ingests.
  const auto objects = testing::HttpGet(port_, "/v1/objects?t=latest").value();
  ASSERT_EQ(objects.status, 200) << objects.body;
  EXPECT_EQ(JsonOf(objects)["tick"], frames[5].tick);
  EXPECT_GE(JsonOf(objects)["objects"].size(), 10u) << objects.body;
  json health = Health();
  EXPECT_EQ(health["recording"], true);
  EXPECT_EQ(health["ingest"]["accepted"], 6);
  EXPECT_EQ(health["ingest"]["rejected"], 0);

  // Refusals: each answered with its status and counted; none moves the model.
  const std::string png = Bytes(frames[6].bgr, ".png");
  const std::string t = "t=" + json(frames[6].t).dump();
  const std::string joints = "&joints=" + Csv(frames[6].joints);
  const auto too_big = Post("/v1/frames?" + t + joints, std::string(1024 * 1024 + 1, 'x'));
  EXPECT_EQ(too_big.status, 413) << too_big.body;
  EXPECT_EQ(JsonOf(too_big)["error"]["code"], "payload_too_large");
  const auto six = Post("/v1/frames?" + t + "&joints=0.1,0.2,0.3,0.4,0.5,0.6", png);
  EXPECT_EQ(six.status, 400) << six.body;
  EXPECT_EQ(JsonOf(six)["error"]["code"], "bad_request");
  EXPECT_NE(JsonOf(six)["error"]["message"].get<std::string>().find("joints has 6 values"), std::string::npos) << six.body;
  const auto words = Post("/v1/frames?" + t + "&joints=a,b,c,d,e,f,g", png);
  EXPECT_EQ(words.status, 400) << words.body;
  EXPECT_NE(words.body.find("joints"), std::string::npos) << words.body;
  const auto backwards = Post("/v1/frames?t=0.05" + joints, png);
  EXPECT_EQ(backwards.status, 400) << backwards.body;
  EXPECT_NE(backwards.body.find("previous frame"), std::string::npos) << backwards.body;
  const auto text = Post("/v1/frames?" + t + joints, png, "text/plain");
  EXPECT_EQ(text.status, 415) << text.body;
  const auto lie = Post("/v1/frames?" + t + joints, png, "image/jpeg");
  EXPECT_EQ(lie.status, 415) << lie.body;
  const auto garbage = Post("/v1/frames?" + t + joints, "GIF89a....", "image/png");
  EXPECT_EQ(garbage.status, 400) << garbage.body;
  const auto get = testing::HttpGet(port_, "/v1/frames");
  EXPECT_EQ(get.value().status, 405);

  health = Health();
  EXPECT_EQ(health["ingest"]["accepted"], 6);
  EXPECT_EQ(health["ingest"]["rejected"], 8) << health.dump();
  EXPECT_EQ(health["ingest"]["rejected_by"]["payload_too_large"], 1) << health.dump();
  EXPECT_EQ(health["ingest"]["rejected_by"]["joint_count"], 1) << health.dump();
  EXPECT_EQ(health["ingest"]["rejected_by"]["bad_parameter"], 1) << health.dump();
  EXPECT_EQ(health["ingest"]["rejected_by"]["time_not_increasing"], 1) << health.dump();
  EXPECT_EQ(health["ingest"]["rejected_by"]["media_type"], 2) << health.dump();
  EXPECT_EQ(health["ingest"]["rejected_by"]["not_png_or_jpeg"], 1) << health.dump();
  EXPECT_EQ(JsonOf(testing::HttpGet(port_, "/v1/objects?t=latest").value())["tick"], frames[5].tick);

  // The next good frame still goes in.
  EXPECT_EQ(PostFrame(frames[6]).status, 200);
  child_->Signal(SIGINT);
  const ChildExit done = child_->Wait(kExitTimeout);
  EXPECT_EQ(done.code, 0) << done.err;
  EXPECT_NE(done.out.find("7 frames ingested, 8 rejected"), std::string::npos) << done.out;
  const auto reader = OpenReader(db_.path());
  EXPECT_TRUE(reader->Finished());
  EXPECT_EQ(reader->LatestTick(), frames[6].tick);
}

TEST_F(CliIngestServeTest, ATokenGuardsTheWriteEndpoint) {
  ASSERT_NO_FATAL_FAILURE(Start({"--token", "s3cret"}));
  const auto& frames = Frames().frames;
  const auto anonymous = PostFrame(frames[0]);
  EXPECT_EQ(anonymous.status, 401) << anonymous.body;
  EXPECT_EQ(JsonOf(anonymous)["error"]["code"], "unauthorized");
  EXPECT_EQ(PostFrame(frames[0], ".png", "Authorization: Bearer wrong\r\n").status, 401);
  EXPECT_EQ(PostFrame(frames[0], ".png", "Authorization: Bearer s3cret\r\n").status, 200);
  // Reading needs no token.
  EXPECT_EQ(testing::HttpGet(port_, "/v1/objects?t=latest").value().status, 200);
  const json health = Health();
  EXPECT_EQ(health["ingest"]["accepted"], 1);
  EXPECT_EQ(health["ingest"]["rejected_by"]["unauthorized"], 2);
}

}  // namespace
}  // namespace simrip
