// SimRip tests — the inspector page (web/) in headless Chromium against the real `simrip demo`:
// live mode over a recording, then the finished episode through the slider, the viewpoints, the
// event marks and the tracks canvas, each checked against the API the test asks itself.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <boost/beast/core/detail/base64.hpp>

#include "query/mental_drawing.hpp"
#include "render/camera.hpp"
#include "tests/cli/cli_support.hpp"
#include "tests/web/cdp_session.hpp"
#include "tests/web/chromium_process.hpp"

namespace simrip {
namespace {

using namespace cli_testing;  // NOLINT: the shared helpers of the command-line tests
using testing::CdpSession;
using testing::ChromiumProcess;

constexpr double kRecordedSeconds = 6.0;
constexpr milliseconds kSettleTimeout{15000};

//! A JavaScript string literal of `text`.
std::string JsString(const std::string& text) { return json(text).dump(); }

//! The demo server, recording glance_and_drag for a few seconds and then serving it, and a
//! browser on its page. Shared by the tests of one run: the first sees the recording live.
struct Session {
  TempFolder folder{"simrip-web"};
  std::unique_ptr<ChildProcess> demo;
  std::uint16_t port = 0;
  std::unique_ptr<ChromiumProcess> chromium;
  std::unique_ptr<CdpSession> cdp;

  std::string PageUrl() const {
    std::string url = "http://127.0.0.1:";
    url += std::to_string(port);
    return url + "/";
  }

  ~Session() {
    if (cdp) {
      try {
        cdp->Call("Browser.close", json::object(), milliseconds(2000));
      } catch (const std::exception&) {
        // Closing may cut the connection before the reply; the process group is killed below.
      }
    }
    cdp.reset();
    if (chromium) chromium->Stop(milliseconds(3000));
  }
};

class InspectorPageTest : public ::testing::Test {
 protected:
  static void TearDownTestSuite() { session_.reset(); }

  void SetUp() override {
    ASSERT_TRUE(std::filesystem::exists(testing::kChromiumPath))
        << testing::kChromiumPath << " is missing: scripts/setup installs chromium (Debian's package), "
        << "which these tests need to drive the inspector page";
    if (!session_) {
      ASSERT_NO_FATAL_FAILURE(StartSession());
    }
    ASSERT_TRUE(session_->cdp) << "the server or the browser did not start (see the first test's failure)";
  }

  static void StartSession() {
    session_ = std::make_unique<Session>();
    Session& s = *session_;
    const std::string db = (s.folder.path() / "inspector.db").string();
    s.demo = std::make_unique<ChildProcess>(Simrip(
        {"demo", "--scenario", "glance_and_drag", "--port", "0", "--seconds", "6", "--db", db}));
    const std::optional<std::string> first = s.demo->ReadLine(kStartTimeout);
    ASSERT_TRUE(first.has_value()) << "no listening line; " << s.demo->Wait(kExitTimeout).err;
    s.port = ListeningPort(*first).value_or(0);
    ASSERT_NE(s.port, 0) << "the first line should be the listening line: '" << *first << "'";
    const std::filesystem::path profile = s.folder.path() / "chromium";
    std::filesystem::create_directories(profile);
    try {
      s.chromium = std::make_unique<ChromiumProcess>(s.PageUrl(), profile);
      const std::uint16_t devtools = s.chromium->DevToolsPort(kSettleTimeout);
      s.cdp = std::make_unique<CdpSession>(devtools, testing::PageTargetPath(devtools));
    } catch (const std::exception& error) {
      s.cdp.reset();
      FAIL() << error.what() << "\nchromium's log:\n" << (s.chromium ? s.chromium->Log() : "");
    }
  }

  static json Eval(const std::string& expression) { return session_->cdp->Evaluate(expression); }

  static json State() { return Eval("window.inspectorState ?? null"); }

  //! Polls the JavaScript `condition` until it holds; false (with the state printed) if it
  //! does not within the deadline. A page between documents counts as not yet.
  static bool WaitFor(const std::string& condition, milliseconds timeout = kSettleTimeout) {
    std::string expression = "Boolean(";
    expression += condition;
    expression += ")";
    const bool held = PollUntil(timeout, [&] {
      try {
        return Eval(expression) == true;
      } catch (const std::exception&) {
        return false;
      }
    });
    if (!held) {
      std::cerr << "never held: " << condition << "\ninspectorState: " << State().dump()
                << "\n#status: " << Eval("document.querySelector('#status')?.textContent ?? null") << "\n";
    }
    return held;
  }

  static json Api(const std::string& target) {
    const auto reply = testing::HttpGet(session_->port, target);
    if (!reply || reply->status != 200) {
      ADD_FAILURE() << "GET " << target << ": " << (reply ? reply->body : reply.error());
      return json::object();
    }
    return JsonOf(*reply);
  }

  static json DefaultEpisode() {
    const json answer = Api("/v1/episodes");
    for (const json& episode : answer.value("episodes", json::array())) {
      if (episode["id"] == answer["default"]) return episode;
    }
    ADD_FAILURE() << "no default episode: " << answer.dump();
    return json::object();
  }

  //! `path` ("/v1/objects?t=1") about the page's episode.
  static std::string AboutEpisode(const std::string& path) {
    std::string target = path;
    target += path.find('?') == std::string::npos ? "?episode=" : "&episode=";
    return target + DefaultEpisode().value("id", "");
  }

  //! Waits for the recording to finish, then loads the page afresh and waits until it shows
  //! the whole episode with its tracks drawn.
  static void OpenFinishedPage() {
    ASSERT_TRUE(PollUntil(kSettleTimeout, [] { return DefaultEpisode().value("finished", false); }))
        << "the demo's recording never finished: " << DefaultEpisode().dump();
    // The old document's state must not pass for the new one's.
    Eval("window.staleInspector = true");
    session_->cdp->Call("Page.navigate", {{"url", session_->PageUrl()}});
    std::string settled = "!window.staleInspector && window.inspectorState?.settled && inspectorState.tracks > 0 && inspectorState.tLatest >= ";
    settled += std::to_string(kRecordedSeconds);
    ASSERT_TRUE(WaitFor(settled));
  }

  //! Sets the slider as a hand would (value, then an input event) and waits until the
  //! objects and the picture of time t are shown.
  static void SeekTo(double t) {
    const std::string value = json(t).dump();
    std::string act = "(() => { const slider = document.querySelector('#slider'); slider.value = String(";
    act += value;
    act += "); slider.dispatchEvent(new Event('input')); })()";
    Eval(act);
    std::string shown = "inspectorState.settled && inspectorState.objectsT === ";
    shown += value;
    shown += " && Number(new URL(inspectorState.renderUrl, location.href).searchParams.get('t')) === ";
    shown += value;
    ASSERT_TRUE(WaitFor(shown)) << "the page never showed t=" << t;
  }

  static std::string RenderParam(const std::string& name) {
    std::string expression = "new URL(inspectorState.renderUrl, location.href).searchParams.get(";
    expression += JsString(name);
    expression += ")";
    const json value = Eval(expression);
    return value.is_string() ? value.get<std::string>() : "(absent)";
  }

  //! Clicks the viewpoint button and waits for its picture (or the server's refusal of it).
  static void ChooseViewer(const std::string& viewer) {
    std::string act = "document.querySelector('[data-viewer=";
    act += viewer;
    act += "]').click()";
    Eval(act);
    std::string shown = "inspectorState.settled && inspectorState.viewer === ";
    shown += JsString(viewer);
    std::string drawn = viewer == "orbit" ? std::string("eye=") : "viewer=" + viewer;
    shown += " && inspectorState.renderUrl.includes(";
    shown += JsString(drawn);
    shown += ")";
    ASSERT_TRUE(WaitFor(shown)) << "no picture from " << viewer;
  }

  //! A hash of the pixels #render shows, read back through a canvas.
  static std::string PictureHash() {
    return Eval(R"js((async () => {
      const image = document.querySelector('#render');
      await image.decode();
      const canvas = document.createElement('canvas');
      canvas.width = image.naturalWidth;
      canvas.height = image.naturalHeight;
      const context = canvas.getContext('2d');
      context.drawImage(image, 0, 0);
      const pixels = context.getImageData(0, 0, canvas.width, canvas.height).data;
      let hash = 2166136261;
      for (const byte of pixels) hash = Math.imul(hash ^ byte, 16777619);
      return `${canvas.width}x${canvas.height}:${(hash >>> 0).toString(16)}`;
    })())js")
        .get<std::string>();
  }

  static inline std::unique_ptr<Session> session_;
};

//! [id, status] of each object, as the page's rows carry them or as the API answers.
using Rows = std::vector<std::pair<std::string, std::string>>;

Rows PageRows(const json& rows) {
  Rows out;
  for (const json& row : rows) out.emplace_back(row[0].get<std::string>(), row[1].get<std::string>());
  return out;
}

Rows ApiRows(const json& objects) {
  Rows out;
  for (const json& object : objects) out.emplace_back(object["id"].get<std::string>(), object["status"].get<std::string>());
  return out;
}

TEST_F(InspectorPageTest, ListsTheEpisodeAndFollowsTheRecordingLiveUntilItEnds) {
  const json episode = DefaultEpisode();
  const std::string id = episode.value("id", "");
  ASSERT_TRUE(episode.value("recording", false)) << "the recording ended before the test could watch it: " << episode.dump();
  std::string listed = "inspectorState?.episode === ";
  listed += JsString(id);
  listed += " && [...document.querySelectorAll('#episode-select option')].some((o) => o.value === inspectorState.episode)";
  listed += " && !document.querySelector('#live').disabled";
  ASSERT_TRUE(WaitFor(listed)) << "the page should list and pick the recording episode " << id;

  // Readings of the page while it follows, taken until the server ends the stream.
  Eval("document.querySelector('#live').click()");
  std::vector<json> readings;
  const bool ended_by_server = PollUntil(milliseconds(20000), [&] {
    const json reading = Eval(R"js(({
      live: inspectorState.live, t: inspectorState.t, tLatest: inspectorState.tLatest,
      slider: Number(document.querySelector('#slider').value),
      objects: inspectorState.objects.length, rows: document.querySelectorAll('#objects tr[data-id]').length,
      renderT: inspectorState.renderUrl && Number(new URL(inspectorState.renderUrl, location.href).searchParams.get('t')),
    }))js");
    if (reading["live"] == true) readings.push_back(reading);
    return reading["live"] == false;
  });
  ASSERT_TRUE(ended_by_server) << "the live stream should end with the recording";
  ASSERT_GE(readings.size(), 2u) << "the page was live too briefly to watch; the recording ran out first";
  const json& first = readings.front();
  const json& last = readings.back();
  EXPECT_GT(last["t"].get<double>(), first["t"].get<double>()) << "live mode moves t forward";
  for (std::size_t i = 0; i < readings.size(); ++i) {
    const json& reading = readings[i];
    EXPECT_EQ(reading["t"], reading["tLatest"]) << "the slider's end follows the latest time: " << reading.dump();
    EXPECT_NEAR(reading["slider"].get<double>(), reading["t"].get<double>(), 1e-9) << reading.dump();
    if (i > 0) {
      EXPECT_GE(reading["t"].get<double>(), readings[i - 1]["t"].get<double>()) << reading.dump();
    }
  }
  // By the end perception has found all five tokens, and the picture has followed.
  EXPECT_EQ(last["objects"], 5) << last.dump();
  EXPECT_EQ(last["rows"], 5) << last.dump();
  const bool picture_followed = std::any_of(readings.begin(), readings.end(), [&](const json& reading) {
    return reading["renderT"].is_number() && reading["renderT"].get<double>() > first["t"].get<double>();
  });
  EXPECT_TRUE(picture_followed) << "no picture of a later time was shown while live; last: " << last.dump();

  // The page stays on the last state, and the episode no longer records.
  ASSERT_TRUE(WaitFor("document.querySelector('#live').disabled"));
  const json ended = State();
  EXPECT_EQ(ended["t"], kRecordedSeconds) << ended.dump();
  EXPECT_EQ(ended["tLatest"], kRecordedSeconds) << ended.dump();
  EXPECT_TRUE(ended["lastError"].is_null()) << ended.dump();
  const std::string status = Eval("document.querySelector('#status').textContent");
  EXPECT_NE(status.find("recording ended"), std::string::npos) << status;
  EXPECT_EQ(Eval("document.querySelector('#slider').max"), "6");
}

TEST_F(InspectorPageTest, TheSliderMovesTheTimeThePictureAndTheObjectsAsTheApiAnswers) {
  ASSERT_NO_FATAL_FAILURE(OpenFinishedPage());
  std::map<double, std::map<std::string, json>> positions;
  std::map<double, Rows> rows;
  for (const double t : {1.0, 5.0, 6.0}) {
    ASSERT_NO_FATAL_FAILURE(SeekTo(t));
    const json state = State();
    EXPECT_EQ(state["t"], t);
    EXPECT_EQ(std::stod(RenderParam("t")), t);
    const std::string time_text = Eval("document.querySelector('#time').textContent");
    char shown[16];
    std::snprintf(shown, sizeof shown, "%.2f", t);
    EXPECT_NE(time_text.find(shown), std::string::npos) << time_text;

    const json answer = Api(AboutEpisode("/v1/objects?t=" + json(t).dump()));
    rows[t] = PageRows(Eval("[...document.querySelectorAll('#objects tr[data-id]')].map((row) => [row.dataset.id, row.dataset.status])"));
    EXPECT_EQ(rows[t], ApiRows(answer["objects"])) << "at t=" << t;
    ASSERT_EQ(state["objects"].size(), answer["objects"].size());
    for (std::size_t i = 0; i < answer["objects"].size(); ++i) {
      const json& object = answer["objects"][i];
      EXPECT_EQ(state["objects"][i]["position"], object["position"]) << object.dump();
      positions[t][object["id"].get<std::string>()] = object["position"];
    }
  }
  EXPECT_TRUE(rows[1.0].empty()) << "perception finds the first token at t=1.31";
  EXPECT_EQ(rows[5.0].size(), 5u);
  bool moved = false;
  for (const auto& [id, position] : positions[5.0]) moved = moved || positions[6.0][id] != position;
  EXPECT_TRUE(moved) << "the user drags the red ball after t=5.5, so some position differs at t=6";
}

TEST_F(InspectorPageTest, EachViewpointDrawsItsOwnPictureAndTheUsersIsRefusedBeforeTheUserIsSeen) {
  ASSERT_NO_FATAL_FAILURE(OpenFinishedPage());
  ASSERT_NO_FATAL_FAILURE(SeekTo(5.0));
  std::map<std::string, std::string> hashes;
  for (const std::string viewer : {"top", "robot", "user"}) {
    ASSERT_NO_FATAL_FAILURE(ChooseViewer(viewer));
    EXPECT_EQ(RenderParam("viewer"), viewer);
    EXPECT_TRUE(State()["renderError"].is_null()) << State().dump();
    hashes[viewer] = PictureHash();
  }
  EXPECT_NE(hashes["top"], hashes["robot"]);
  EXPECT_NE(hashes["robot"], hashes["user"]);
  EXPECT_NE(hashes["top"], hashes["user"]);

  // The free orbit: an eye the page computes, turned by dragging across the picture.
  ASSERT_NO_FATAL_FAILURE(ChooseViewer("orbit"));
  EXPECT_EQ(RenderParam("viewer"), "(absent)");
  EXPECT_EQ(RenderParam("look"), "0,0,0");
  const std::string eye = RenderParam("eye");
  const std::string orbit_hash = PictureHash();
  const json box = Eval("(() => { const r = document.querySelector('#render').getBoundingClientRect(); "
                        "return [r.x + r.width / 2, r.y + r.height / 2]; })()");
  const double x = box[0];
  const double y = box[1];
  auto mouse = [&](const char* type, double at_x) {
    session_->cdp->Call("Input.dispatchMouseEvent",
                        {{"type", type}, {"x", at_x}, {"y", y}, {"button", "left"}, {"buttons", 1}, {"clickCount", 1}});
  };
  mouse("mousePressed", x);
  mouse("mouseMoved", x + 80);
  mouse("mouseReleased", x + 80);
  std::string turned = "inspectorState.settled && !inspectorState.renderUrl.includes(";
  turned += JsString(eye);
  turned += ")";
  ASSERT_TRUE(WaitFor(turned)) << "dragging should turn the orbit's eye from " << eye;
  EXPECT_NE(PictureHash(), orbit_hash);

  // No user is tracked at t=0: the page shows the server's message instead of a picture.
  ASSERT_NO_FATAL_FAILURE(ChooseViewer("user"));
  ASSERT_NO_FATAL_FAILURE(SeekTo(0.0));
  const json refused = State();
  ASSERT_TRUE(refused["renderError"].is_string()) << refused.dump();
  EXPECT_NE(refused["renderError"].get<std::string>().find("no user is tracked"), std::string::npos) << refused.dump();
  const json message = Eval("(() => { const m = document.querySelector('#render-message'); "
                            "return [getComputedStyle(m).display, m.textContent]; })()");
  EXPECT_NE(message[0], "none") << "the refusal should be visible";
  EXPECT_EQ(message[1], refused["renderError"]);
  EXPECT_TRUE(refused["lastError"].is_null()) << "a refused viewpoint is not a failure: " << refused.dump();
}

TEST_F(InspectorPageTest, TheEventMarksAreTheEpisodesEventsAndClickingOneSeeksThere) {
  ASSERT_NO_FATAL_FAILURE(OpenFinishedPage());
  const json events = Api(AboutEpisode("/v1/events"))["events"];
  ASSERT_FALSE(events.empty());
  const json marks = Eval("[...document.querySelectorAll('#events .mark')].map((m) => "
                          "({t: Number(m.dataset.t), type: m.dataset.type, object: m.dataset.object, title: m.title}))");
  EXPECT_EQ(State()["events"], events.size());
  ASSERT_EQ(marks.size(), events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(marks[i]["t"], events[i]["t"]);
    EXPECT_EQ(marks[i]["type"], events[i]["type"]);
    EXPECT_EQ(marks[i]["object"], events[i]["object"]);
    const std::string title = marks[i]["title"];
    EXPECT_NE(title.find(events[i]["type"].get<std::string>()), std::string::npos) << title;
    EXPECT_NE(title.find(events[i]["object"].get<std::string>()), std::string::npos) << title;
  }
  const std::size_t last = events.size() - 1;
  std::string click = "document.querySelectorAll('#events .mark')[";
  click += std::to_string(last);
  click += "].click()";
  Eval(click);
  std::string seeked = "inspectorState.settled && inspectorState.objectsT === ";
  seeked += events[last]["t"].dump();
  ASSERT_TRUE(WaitFor(seeked));
  EXPECT_EQ(State()["t"], events[last]["t"]);
}

TEST_F(InspectorPageTest, PlayingAtFourTimesRunsTheTimelineToItsEndAndPauses) {
  ASSERT_NO_FATAL_FAILURE(OpenFinishedPage());
  ASSERT_NO_FATAL_FAILURE(SeekTo(4.0));
  Eval("(() => { const speed = document.querySelector('#speed'); speed.value = '4'; "
       "speed.dispatchEvent(new Event('change')); document.querySelector('#play').click(); })()");
  ASSERT_TRUE(WaitFor("inspectorState.playing && inspectorState.t > 4"));
  const double playing = State()["t"];
  ASSERT_TRUE(WaitFor("!inspectorState.playing && inspectorState.settled")) << "playing should stop at the end";
  const json stopped = State();
  EXPECT_EQ(stopped["t"], kRecordedSeconds) << stopped.dump();
  EXPECT_GT(stopped["t"].get<double>(), playing);
  EXPECT_EQ(stopped["objectsT"], kRecordedSeconds) << "the objects follow the play: " << stopped.dump();
  EXPECT_EQ(std::stod(RenderParam("t")), kRecordedSeconds);
  EXPECT_EQ(Eval("document.querySelector('#play').textContent"), "Play");
}

//! Whether an RGBA pixel is clearly red (the red ball: rgb 141, 22, 22, shaded).
bool IsRed(const json& pixel) {
  const int r = pixel[0];
  const int g = pixel[1];
  const int b = pixel[2];
  return r > g + 50 && r > b + 50;
}

TEST_F(InspectorPageTest, TheTracksCanvasDrawsTheRedBallsTrackWhereTheRendererDrawsTheBall) {
  ASSERT_NO_FATAL_FAILURE(OpenFinishedPage());
  const json view = State()["topView"];
  EXPECT_EQ(view["hfov"], kViewHorizontalFov) << "the page's projection must use the renderer's field of view";
  const json latest = Api(AboutEpisode("/v1/objects?t=latest"));
  json red;
  for (const json& object : latest["objects"]) {
    if (object["color"]["name"] == "red") red = object;
  }
  ASSERT_TRUE(red.is_object()) << "glance_and_drag has a red ball";
  const json samples = Api(AboutEpisode("/v1/objects/" + red["id"].get<std::string>() + "/track?from=0&to=latest&step=0.1"))["samples"];
  ASSERT_GE(samples.size(), 2u);

  // The renderer's own camera for the page's eye and look, as the server sets it up.
  const auto vec = [](const json& v) { return Eigen::Vector3d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>()); };
  const render::Camera camera{render::IntrinsicsFromHorizontalFov(view["width"].get<int>(), view["height"].get<int>(), kViewHorizontalFov),
                              render::LookAt(vec(view["eye"]), vec(view["look"])).value()};
  const auto pixel_of = [&](const json& sample) {
    const Eigen::Vector2d uv = render::Project(camera, vec(sample["position"])).value();
    return std::pair<int, int>(static_cast<int>(std::floor(uv.x() + 0.5)), static_cast<int>(std::floor(uv.y() + 0.5)));
  };
  const auto start = pixel_of(samples.front());
  const auto end = pixel_of(samples.back());
  EXPECT_GT(std::hypot(end.first - start.first, end.second - start.second), 10.0) << "the ball is dragged";

  // The background the page drew under the tracks, fetched again by the page for the test.
  std::string background = R"js((async () => {
    const v = inspectorState.topView;
    const url = `/v1/render?episode=${inspectorState.episode}&t=latest&eye=${v.eye.join(',')}&look=${v.look.join(',')}&width=${v.width}&height=${v.height}`;
    const picture = await createImageBitmap(await (await fetch(url)).blob());
    const canvas = new OffscreenCanvas(picture.width, picture.height);
    const context = canvas.getContext('2d');
    context.drawImage(picture, 0, 0);
    const tracks = document.querySelector('#tracks').getContext('2d');
    return POINTS.map(([x, y]) => [Array.from(tracks.getImageData(x, y, 1, 1).data), Array.from(context.getImageData(x, y, 1, 1).data)]);
  })())js";
  const json points = json::array({{start.first, start.second}, {end.first, end.second}});
  background.replace(background.find("POINTS"), 6, points.dump());
  const json sampled = Eval(background);
  const json& rgb = red["color"]["rgb"];
  for (std::size_t i = 0; i < 2; ++i) {
    const json& drawn = sampled[i][0];
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(drawn[c].get<int>(), rgb[c].get<int>(), 8) << "track pixel " << points[i] << ": " << drawn << " vs " << rgb;
    }
  }
  // Where the track starts the render shows the table; where it ends, the ball itself: the
  // mapping puts the track where the renderer draws the object.
  EXPECT_FALSE(IsRed(sampled[0][1])) << "background at the track's start " << points[0] << ": " << sampled[0][1];
  EXPECT_TRUE(IsRed(sampled[1][1])) << "background at the track's end " << points[1] << ": " << sampled[1][1];
}

TEST_F(InspectorPageTest, SavesAFullPageScreenshot) {
  ASSERT_NO_FATAL_FAILURE(OpenFinishedPage());
  ASSERT_NO_FATAL_FAILURE(SeekTo(5.0));
  const json metrics = session_->cdp->Call("Page.getLayoutMetrics");
  const json& size = metrics["cssContentSize"];
  const json shot = session_->cdp->Call(
      "Page.captureScreenshot",
      {{"format", "png"},
       {"captureBeyondViewport", true},
       {"clip", {{"x", 0}, {"y", 0}, {"width", size["width"]}, {"height", size["height"]}, {"scale", 1}}}});
  const std::string base64 = shot["data"];
  std::string png(boost::beast::detail::base64::decoded_size(base64.size()), '\0');
  png.resize(boost::beast::detail::base64::decode(png.data(), base64.data(), base64.size()).first);
  const std::filesystem::path path = std::filesystem::path(SIMRIP_ARTIFACTS_DIR) / "inspector.png";
  WriteFile(path, png);
  std::cout << "screenshot: " << path.string() << "\n";
  EXPECT_TRUE(png.starts_with("\x89PNG\r\n\x1a\n")) << "not a PNG";
  EXPECT_GT(png.size(), 20000u) << "a page with two pictures and a table is more than a blank PNG";
  EXPECT_EQ(FileBytes(path), png);
}

}  // namespace
}  // namespace simrip
