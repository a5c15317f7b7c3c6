// SimRip — `simrip ingest`: a real robot's camera frames (PNG or JPEG) with their timestamps and
// sensed joint angles into a new episode, through the simulated camera's very perception. From a
// manifest file (one JSON line per frame), or live over HTTP (POST /v1/frames) while the same
// server answers queries on the growing episode.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <mutex>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "recorder/ingest_source.hpp"
#include "sensing/frame_decode.hpp"
#include "app/cli_commands.hpp"
#include "app/cli_options.hpp"
#include "ports/frame_sink.hpp"
#include "app/stop_signal.hpp"

namespace simrip {
namespace {

struct IngestArgs {
  std::string manifest;
  std::string out;
  bool serve = false;
  std::uint16_t port = 8080;
  std::string bind = "127.0.0.1";
  std::string token;
  int threads = 2;
  std::string head_detector = "skin";
  std::string calibration;
  double t0 = 0.0;
  int face_every = 1;
};

//! What every ingest starts from: the user's head found as asked, the camera as calibrated,
//! times from t0. Why not, when the calibration file cannot be used.
std::expected<IngestConfig, std::string> ConfigFor(const IngestArgs& args) {
  IngestConfig config;
  config.perception.vision.head_detector = args.head_detector == "face" ? HeadDetector::kFace : HeadDetector::kSkin;
  config.perception.vision.face_every = args.face_every;
  config.t0 = args.t0;
  if (!args.calibration.empty()) {
    auto calibration = ReadCalibration(args.calibration);
    if (!calibration) return std::unexpected(calibration.error());
    config.calibration = std::move(*calibration);
  }
  return config;
}

//! Loopback addresses only: anything else (0.0.0.0 included) reaches other machines.
bool IsLoopback(const std::string& address) { return address.starts_with("127.") || address == "::1"; }

std::string Describe(const IngestCounts& counts) {
  std::string text = std::to_string(counts.accepted) + " frame" + (counts.accepted == 1 ? "" : "s") + " ingested, " +
                     std::to_string(counts.rejected) + " rejected";
  std::string reasons;
  for (const auto& [reason, count] : counts.rejected_by) {
    reasons += (reasons.empty() ? "" : ", ") + reason + " " + std::to_string(count);
  }
  return reasons.empty() ? text : text + " (" + reasons + ")";
}

// --- the manifest -------------------------------------------------------------------------

//! One manifest line, its values checked for type only: IngestSource judges them.
struct ManifestFrame {
  std::filesystem::path image;
  double t = 0.0;
  std::vector<double> joints;
  std::optional<std::vector<double>> forces;
  std::optional<double> gripper;
};

std::expected<std::vector<double>, std::string> Numbers(const nlohmann::json& line, const char* name) {
  const nlohmann::json& value = line[name];
  if (!value.is_array()) return std::unexpected(std::string("\"") + name + "\" must be an array of numbers");
  std::vector<double> numbers;
  for (const nlohmann::json& item : value) {
    if (!item.is_number()) return std::unexpected(std::string("\"") + name + "\" holds a value that is not a number");
    numbers.push_back(item.get<double>());
  }
  return numbers;
}

std::expected<ManifestFrame, std::string> ParseLine(const std::string& text, const std::filesystem::path& folder) {
  nlohmann::json line;
  try {
    line = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    return std::unexpected(std::string("not JSON: ") + error.what());
  }
  if (!line.is_object()) return std::unexpected("a line must be a JSON object {\"image\",\"t\",\"joints\",...}");
  for (const auto& [key, value] : line.items()) {
    if (key != "image" && key != "t" && key != "joints" && key != "forces" && key != "gripper") {
      return std::unexpected("unknown field \"" + key.substr(0, 40) + "\"; a line has image, t, joints, forces, gripper");
    }
  }
  ManifestFrame frame;
  if (!line.contains("image") || !line["image"].is_string() || line["image"].get<std::string>().empty()) {
    return std::unexpected("\"image\" must be the image file's path (relative to the manifest's folder)");
  }
  frame.image = line["image"].get<std::string>();
  if (frame.image.is_relative()) frame.image = folder / frame.image;
  if (!line.contains("t") || !line["t"].is_number()) return std::unexpected("\"t\" must be the frame's time in seconds");
  frame.t = line["t"].get<double>();
  if (!line.contains("joints")) return std::unexpected("\"joints\" is missing: give the 7 sensed joint angles");
  auto joints = Numbers(line, "joints");
  if (!joints) return std::unexpected(joints.error());
  frame.joints = std::move(*joints);
  if (line.contains("forces")) {
    auto forces = Numbers(line, "forces");
    if (!forces) return std::unexpected(forces.error());
    frame.forces = std::move(*forces);
  }
  if (line.contains("gripper")) {
    if (!line["gripper"].is_number()) return std::unexpected("\"gripper\" must be a number, 0 open .. 1 closed");
    frame.gripper = line["gripper"].get<double>();
  }
  return frame;
}

std::expected<std::string, std::string> ReadImage(const std::filesystem::path& path, std::size_t max_bytes) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) return std::unexpected(path.string() + ": cannot read the image: " + error.message());
  if (size > max_bytes) {
    return std::unexpected(path.string() + ": the image is " + std::to_string(size) + " bytes, over the limit of " +
                           std::to_string(max_bytes));
  }
  std::ifstream in(path, std::ios::binary);
  std::string bytes(std::istreambuf_iterator<char>(in), {});
  if (!in.good() && !in.eof()) return std::unexpected(path.string() + ": cannot read the image");
  return bytes;
}

std::optional<std::span<const double>> SpanOf(const std::optional<std::vector<double>>& values) {
  if (!values) return std::nullopt;
  return std::span<const double>(*values);
}

int IngestManifest(const IngestArgs& args) {
  const std::filesystem::path manifest(args.manifest);
  std::ifstream in(manifest);
  if (!in) {
    std::cerr << "simrip ingest: cannot read the manifest " << manifest.string() << "\n";
    return kExitFailure;
  }
  const auto config = ConfigFor(args);
  if (!config) {
    std::cerr << "simrip ingest: " << config.error() << "\n";
    return kExitFailure;
  }
  auto source = IngestSource::Create(args.out, *config);
  if (!source) {
    std::cerr << "simrip ingest: " << source.error().message << "\n";
    return kExitFailure;
  }
  const std::filesystem::path folder = manifest.parent_path();
  const sensing::DecodeLimits limits;
  bool store_failed = false;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank lines are no frames
    const std::string where = manifest.string() + ":" + std::to_string(number) + ": ";
    const auto refuse = [&](std::string_view reason, const std::string& message) {
      (*source)->CountRejected(reason);
      std::cerr << "simrip ingest: " << where << message << "\n";
    };
    auto frame = ParseLine(text, folder);
    if (!frame) {
      refuse("bad_line", frame.error());
      continue;
    }
    auto bytes = ReadImage(frame->image, limits.max_bytes);
    if (!bytes) {
      refuse("unreadable_image", bytes.error());
      continue;
    }
    auto decoded = sensing::DecodeFrame(*bytes, limits);
    if (!decoded) {
      refuse(sensing::DecodeErrorName(decoded.error().code), frame->image.string() + ": " + decoded.error().message);
      continue;
    }
    // Accept counts its own rejections.
    const auto accepted =
        (*source)->Accept(frame->t, decoded->bgr, frame->joints, SpanOf(frame->forces), frame->gripper);
    if (!accepted) {
      std::cerr << "simrip ingest: " << where << accepted.error().message << "\n";
      if (accepted.error().reason == IngestRejection::kStore) {
        store_failed = true;
        break;
      }
    }
  }
  const auto finished = (*source)->Finish();
  if (!finished) {
    std::cerr << "simrip ingest: " << finished.error().message << "\n";
    return kExitFailure;
  }
  const IngestCounts& counts = (*source)->counts();
  const double t_end = static_cast<double>((*source)->world().tick()) * (*source)->config().model.dt_seconds();
  std::cout << Describe(counts) << "; the episode is in " << args.out << " (t=0.." << t_end << ")\n";
  return counts.rejected == 0 && !store_failed ? kExitOk : kExitFailure;
}

// --- over HTTP ----------------------------------------------------------------------------

//! POST /v1/frames: decodes the body and hands the frame to the ingest source, one at a time.
class ServedFrames final : public FrameSink {
 public:
  explicit ServedFrames(IngestSource& source) : source_(source) {}

  std::expected<FrameAccepted, FrameRefusal> Accept(const FrameUpload& frame) override {
    std::lock_guard lock(mutex_);
    auto decoded = sensing::DecodeFrame(frame.body);
    if (!decoded) {
      source_.CountRejected(sensing::DecodeErrorName(decoded.error().code));
      return std::unexpected(FrameRefusal{400, "bad_request", decoded.error().message});
    }
    if (sensing::MediaType(decoded->format) != frame.media_type) {
      source_.CountRejected("media_type");
      return std::unexpected(FrameRefusal{415, "unsupported_media_type",
                                          "the body is " + std::string(sensing::MediaType(decoded->format)) +
                                              " but Content-Type says " + std::string(frame.media_type)});
    }
    const auto accepted = source_.Accept(frame.t, decoded->bgr, frame.joints, SpanOf(frame.forces), frame.gripper);
    if (!accepted) {
      if (accepted.error().reason == IngestRejection::kStore) {
        return std::unexpected(FrameRefusal{500, "internal", accepted.error().message});
      }
      return std::unexpected(FrameRefusal{400, "bad_request", accepted.error().message});
    }
    return FrameAccepted{accepted->t, accepted->tick, accepted->frame_t, accepted->objects};
  }

  void CountRejected(std::string_view reason) override {
    std::lock_guard lock(mutex_);
    source_.CountRejected(reason);
  }

  IngestTally Tally() const override {
    std::lock_guard lock(mutex_);
    const IngestCounts& counts = source_.counts();
    return IngestTally{counts.accepted, counts.rejected, counts.rejected_by};
  }

  //! The source's counts, read under the lock.
  IngestCounts Counts() const {
    std::lock_guard lock(mutex_);
    return source_.counts();
  }

 private:
  mutable std::mutex mutex_;
  IngestSource& source_;
};

int IngestServe(const IngestArgs& args) {
  if (!IsLoopback(args.bind) && args.token.empty()) {
    std::cerr << "simrip ingest: --bind " << args.bind
              << " is reachable from other machines; give --token so that only its holders can post frames\n";
    return kExitUsage;
  }
  InstallStopSignal();
  auto config = ConfigFor(args);
  if (!config) {
    std::cerr << "simrip ingest: " << config.error() << "\n";
    return kExitFailure;
  }
  config->options.commit_period = 1;  // a frame is answerable as soon as its POST is answered
  auto source = IngestSource::Create(args.out, *config);
  if (!source) {
    std::cerr << "simrip ingest: " << source.error().message << "\n";
    return kExitFailure;
  }
  ServedFrames frames(**source);
  auto live = LiveServer::Open(args.out);
  if (!live) {
    std::cerr << "simrip ingest: " << live.error() << "\n";
    return kExitFailure;
  }
  live->queries->SetRecording(true);
  HttpServerConfig server_config{.threads = args.threads};
  server_config.handler = HandlerOptions{&frames, args.token};
  if (auto served = live->Serve(args.bind, args.port, server_config); !served) {
    std::cerr << "simrip ingest: " << served.error() << "\n";
    return kExitFailure;
  }
  std::cout << "listening on " << live->url << "\n"
            << "ingesting into " << args.out << " (Ctrl-C stops; the episode stays intact)\n"
            << "post frames: curl --data-binary @frame.png -H 'Content-Type: image/png'"
            << (args.token.empty() ? "" : " -H 'Authorization: Bearer TOKEN'") << " '" << live->url
            << "/v1/frames?t=0.1&joints=0,0,0,0,0,0,0'\n"
            << std::flush;
  WaitForStop();
  live->server->Stop();  // no request is in flight past this
  live->queries->SetRecording(false);
  const auto finished = (*source)->Finish();
  if (!finished) {
    std::cerr << "simrip ingest: " << finished.error().message << "\n";
    return kExitFailure;
  }
  std::cout << "stopped; " << Describe(frames.Counts()) << "; the episode is in " << args.out << "\n";
  return kExitOk;
}

int Ingest(const IngestArgs& args) {
  if (args.serve == !args.manifest.empty()) {
    std::cerr << "simrip ingest: give either --manifest FILE or --serve\n";
    return kExitUsage;
  }
  return args.serve ? IngestServe(args) : IngestManifest(args);
}

}  // namespace

void AddIngestCommand(CLI::App& app, CommandRun& run) {
  CLI::App* command = app.add_subcommand(
      "ingest", "Ingest a real robot's camera frames and joint angles into a new episode, from a manifest or over HTTP");
  auto args = std::make_shared<IngestArgs>();
  command->add_option("--manifest", args->manifest,
                      "JSON lines {\"image\",\"t\",\"joints\":[7],\"forces\":[7],\"gripper\"}; images relative to its folder");
  command->add_option("--out", args->out, "the new episode file")->required();
  command->add_flag("--serve", args->serve, "take frames over HTTP (POST /v1/frames) while serving queries");
  command->add_option("--port", args->port, "TCP port with --serve; 0 picks a free one")->capture_default_str();
  command->add_option("--bind", args->bind, "address to listen on with --serve")->capture_default_str();
  command->add_option("--token", args->token, "bearer token POST /v1/frames requires; needed off loopback");
  command->add_option("--head-detector", args->head_detector,
                      "how the user's head is found: face (OpenCV's Haar cascade, for real images) or skin "
                      "(the skin-colour detector the simulated camera needs)")
      ->check(CLI::IsMember({"skin", "face"}))
      ->capture_default_str();
  command->add_option("--face-every", args->face_every,
                      "with --head-detector face, run the detector on one frame in N; the frames between keep "
                      "the head it found (docs/INGEST.md says how to choose)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  command->add_option("--calibration", args->calibration,
                      "the camera's calibration, as OpenCV's calibration tools write it (cv::FileStorage YAML: "
                      "image_width, image_height, camera_matrix, distortion_coefficients, optionally head_to_camera); "
                      "default: the simulated head camera, 640x480")
      ->check(CLI::ExistingFile);
  command->add_option("--t0", args->t0,
                      "seconds taken off every frame's t: the episode's start, for timestamps in seconds since the epoch")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--threads", args->threads, "server threads")->check(CLI::Range(1, 64))->capture_default_str();
  command->callback([&run, args] { run = [args] { return Ingest(*args); }; });
}

}  // namespace simrip
