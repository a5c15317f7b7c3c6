// SimRip tests — running the demo for the language tests and reading its truth file.
#include "tests/clients/language/tabletop_demo.hpp"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <regex>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include "tests/cli/http_client.hpp"

namespace simrip::language_testing {
namespace {

using std::chrono::milliseconds;

//! Bounds that only matter when something is broken.
constexpr milliseconds kStartTimeout{20000};
constexpr milliseconds kSettleTimeout{120000};

//! One read-only connection per query: the demo keeps writing the file meanwhile (WAL).
class TruthQuery {
 public:
  TruthQuery(const std::string& path, const std::string& sql) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      throw std::runtime_error("cannot open the truth file " + path);
    }
    sqlite3_busy_timeout(db_, 5000);
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK) {
      throw std::runtime_error(std::string("truth query failed: ") + sqlite3_errmsg(db_));
    }
  }
  ~TruthQuery() {
    sqlite3_finalize(statement_);
    sqlite3_close(db_);
  }
  TruthQuery& Bind(int index, std::int64_t value) {
    sqlite3_bind_int64(statement_, index, value);
    return *this;
  }
  TruthQuery& Bind(int index, const std::string& value) {
    sqlite3_bind_text(statement_, index, value.c_str(), -1, SQLITE_TRANSIENT);
    return *this;
  }
  bool Next() { return sqlite3_step(statement_) == SQLITE_ROW; }
  double Real(int column) { return sqlite3_column_double(statement_, column); }
  std::int64_t Int(int column) { return sqlite3_column_int64(statement_, column); }
  std::string Text(int column) { return reinterpret_cast<const char*>(sqlite3_column_text(statement_, column)); }

 private:
  sqlite3* db_ = nullptr;
  sqlite3_stmt* statement_ = nullptr;
};

}  // namespace

TabletopDemo::TabletopDemo(const std::vector<std::string>& scenario_args, double settled) {
  const std::string db = (folder_ / "episode.db").string();
  truth_path_ = (folder_ / "episode.truth.db").string();
  std::vector<std::string> argv{SIMRIP_EXECUTABLE, "demo", "--port", "0", "--db", db, "--lock-step"};
  argv.insert(argv.end(), scenario_args.begin(), scenario_args.end());
  demo_ = std::make_unique<testing::ChildProcess>(argv);
  static const std::regex kListening(R"(listening on (http://127\.0\.0\.1:([0-9]+)))");
  while (true) {
    const std::optional<std::string> line = demo_->ReadLine(kStartTimeout);
    if (!line) throw std::runtime_error("simrip demo did not start: " + demo_->Wait(milliseconds(2000)).err);
    std::smatch match;
    if (std::regex_search(*line, match, kListening)) {
      url_ = match[1];
      port_ = static_cast<std::uint16_t>(std::stoi(match[2]));
      break;
    }
  }
  // A wait posted while the script plays starts when it is over: this first one ends at the
  // same tick whenever it is sent, so the time read after it, and the waits that follow, are
  // the same on every run.
  LetTimePass(0.01);
  const auto deadline = std::chrono::steady_clock::now() + kSettleTimeout;
  while (std::chrono::steady_clock::now() < deadline) {
    auto reply = testing::HttpGet(port_, "/v1/health");
    const double t = reply && reply->status == 200 ? nlohmann::json::parse(reply->body).value("t_latest", 0.0) : 0.0;
    if (t >= settled) {
      WaitForTruth(static_cast<std::int64_t>(std::llround(settled * 100)));
      return;
    }
    LetTimePass(std::max(0.01, std::ceil((settled - t) * 100.0) / 100.0));
  }
  throw std::runtime_error("the demo's episode did not reach t=" + std::to_string(settled));
}

void TabletopDemo::LetTimePass(double seconds) const {
  const std::string body = nlohmann::json{{"action", "wait"}, {"seconds", seconds}}.dump();
  const std::string request = "POST /v1/commands HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                              "Content-Length: " + std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body;
  const auto reply = testing::HttpExchange(port_, request, kSettleTimeout);
  if (!reply || reply->status != 200) {
    throw std::runtime_error("the demo did not let time pass: " + (reply ? reply->body : reply.error()));
  }
}

TabletopDemo::~TabletopDemo() {
  if (demo_) {
    demo_->Signal(SIGINT);
    demo_->Wait(milliseconds(10000));
  }
}

std::int64_t TabletopDemo::TruthTick() const {
  TruthQuery q(truth_path_, "SELECT coalesce(max(tick), -1) FROM truth_poses WHERE object = 0");
  return q.Next() ? q.Int(0) : -1;
}

void TabletopDemo::WaitForTruth(std::int64_t tick) const {
  const auto deadline = std::chrono::steady_clock::now() + kSettleTimeout;
  while (TruthTick() < tick) {
    if (std::chrono::steady_clock::now() > deadline) throw std::runtime_error("the truth file stopped growing");
    std::this_thread::sleep_for(milliseconds(50));
  }
}

std::string TabletopDemo::TrueNameAt(const std::array<double, 3>& p, std::int64_t tick) const {
  TruthQuery q(truth_path_,
               "SELECT o.name, p.x, p.y FROM truth_poses p JOIN truth_objects o USING (object) WHERE p.tick = ?");
  q.Bind(1, tick);
  std::string best;
  double best_distance = 0.04;
  while (q.Next()) {
    const double d = std::hypot(q.Real(1) - p[0], q.Real(2) - p[1]);
    if (d < best_distance) best_distance = d, best = q.Text(0);
  }
  return best;
}

TruePoint TabletopDemo::TruePosition(const std::string& name, std::int64_t tick) const {
  TruthQuery q(truth_path_,
               "SELECT p.x, p.y, p.z FROM truth_poses p JOIN truth_objects o USING (object) WHERE o.name = ? AND p.tick = ?");
  q.Bind(1, name).Bind(2, tick);
  if (!q.Next()) throw std::runtime_error("no true pose of " + name + " at tick " + std::to_string(tick));
  return {q.Real(0), q.Real(1), q.Real(2)};
}

std::set<std::string> TabletopDemo::RobotTouched(std::int64_t from, std::int64_t to) const {
  TruthQuery q(truth_path_,
               "SELECT DISTINCT o.name FROM truth_contacts c JOIN truth_objects o USING (object) "
               "WHERE c.tick BETWEEN ? AND ? AND c.part IN ('finger', 'arm')");
  q.Bind(1, from).Bind(2, to);
  std::set<std::string> names;
  while (q.Next()) names.insert(q.Text(0));
  return names;
}

double TabletopDemo::TrueMass(const std::string& name) const {
  TruthQuery q(truth_path_, "SELECT mass FROM truth_objects WHERE name = ?");
  q.Bind(1, name);
  if (!q.Next()) throw std::runtime_error("no true object named " + name);
  return q.Real(0);
}

std::vector<std::string> TabletopDemo::TrueNames() const {
  TruthQuery q(truth_path_, "SELECT name FROM truth_objects ORDER BY object");
  std::vector<std::string> names;
  while (q.Next()) names.push_back(q.Text(0));
  return names;
}

}  // namespace simrip::language_testing
