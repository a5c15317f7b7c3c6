// SimRip tests — analysis/csv_layout: fixed columns per kind, rows per element, cells.
#include "analysis/csv_layout.hpp"

#include <gtest/gtest.h>

namespace simrip {
namespace {

using nlohmann::ordered_json;

std::size_t ColumnOf(QueryKind kind, const std::string& column) {
  const std::vector<std::string> columns = KindColumns(kind);
  const auto found = std::find(columns.begin(), columns.end(), column);
  EXPECT_NE(found, columns.end()) << column;
  return ErrorColumns().size() + static_cast<std::size_t>(found - columns.begin());
}

TEST(CsvLayout, ColumnsAreDottedPathsUnderTheKind) {
  const std::vector<std::string> object = KindColumns(QueryKind::kObject);
  ASSERT_GE(object.size(), 3u);
  EXPECT_EQ(object[0], "object.t");
  EXPECT_EQ(object[1], "object.tick");
  EXPECT_EQ(object[2], "object.id");
  EXPECT_NE(std::find(object.begin(), object.end(), "object.position.2"), object.end());
  EXPECT_EQ(KindColumns(QueryKind::kTrack),
            (std::vector<std::string>{"track.id", "track.samples.t", "track.samples.tick", "track.samples.position.0",
                                      "track.samples.position.1", "track.samples.position.2", "track.samples.status"}));
  EXPECT_EQ(KindColumns(QueryKind::kEvents),
            (std::vector<std::string>{"events.events.t", "events.events.tick", "events.events.type",
                                      "events.events.object", "events.events.other"}));
}

TEST(CsvLayout, ATrackHasARowPerSample) {
  const ordered_json track = ordered_json::parse(
      R"({"id":"o1","samples":[{"position":[0.1,0.2,0.03],"status":"visible","t":0.5,"tick":50},
                               {"position":[0.15,0.2,0.03],"status":"out_of_view","t":1.0,"tick":100}]})");
  const std::vector<FlatRow> rows = FlattenAnswer(QueryKind::kTrack, track);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].index, 0u);
  EXPECT_EQ(rows[1].index, 1u);
  EXPECT_EQ(rows[1].cells, (std::vector<std::string>{"", "", "o1", "1.0", "100", "0.15", "0.2", "0.03", "out_of_view"}));
}

TEST(CsvLayout, APredictionHasARowPerSampleOfEachTrackThenPerEvent) {
  const ordered_json prediction = ordered_json::parse(
      R"({"events":[{"object":"o1","other":"o2","t":1.2,"tick":120,"type":"collided"}],"horizon":0.2,"step":0.1,
          "t":1.0,"tick":100,"tracks":[
            {"id":"o1","samples":[{"position":[0,0,0],"status":"visible","t":1.1,"tick":110,"velocity":[1,0,0]}]},
            {"id":"o2","samples":[{"position":[1,1,0],"status":"visible","t":1.1,"tick":110,"velocity":[0,0,0]},
                                  {"position":[1,2,0],"status":"gone","t":1.2,"tick":120,"velocity":[0,0,0]}]}]})");
  const std::vector<FlatRow> rows = FlattenAnswer(QueryKind::kSimulate, prediction);
  ASSERT_EQ(rows.size(), 4u);
  const std::size_t id = ColumnOf(QueryKind::kSimulate, "simulate.tracks.id");
  const std::size_t status = ColumnOf(QueryKind::kSimulate, "simulate.tracks.samples.status");
  const std::size_t type = ColumnOf(QueryKind::kSimulate, "simulate.events.type");
  const std::size_t horizon = ColumnOf(QueryKind::kSimulate, "simulate.horizon");
  EXPECT_EQ(rows[0].cells[id], "o1");
  EXPECT_EQ(rows[2].cells[id], "o2");
  EXPECT_EQ(rows[2].cells[status], "gone");
  EXPECT_EQ(rows[2].cells[type], "");
  EXPECT_EQ(rows[3].cells[id], "");
  EXPECT_EQ(rows[3].cells[type], "collided");
  for (const FlatRow& row : rows) EXPECT_EQ(row.cells[horizon], "0.2");
  EXPECT_EQ(rows[3].index, 3u);
}

TEST(CsvLayout, AnErrorOrAnEmptyAnswerIsOneRowWithoutIndex) {
  const std::vector<FlatRow> error = FlattenAnswer(
      QueryKind::kObject, ordered_json::parse(R"({"error":{"code":"unknown_object","message":"no o9"}})"));
  ASSERT_EQ(error.size(), 1u);
  EXPECT_FALSE(error[0].index.has_value());
  EXPECT_EQ(error[0].cells[0], "unknown_object");
  EXPECT_EQ(error[0].cells[1], "no o9");
  EXPECT_EQ(error[0].cells.size(), ErrorColumns().size() + KindColumns(QueryKind::kObject).size());
  const std::vector<FlatRow> none = FlattenAnswer(QueryKind::kEvents, ordered_json::parse(R"({"events":[]})"));
  ASSERT_EQ(none.size(), 1u);
  EXPECT_FALSE(none[0].index.has_value());
}

TEST(CsvLayout, CellsAreShortestNumbersAndPlainText) {
  EXPECT_EQ(CellText(ordered_json(0.1)), "0.1");
  EXPECT_EQ(CellText(ordered_json(12)), "12");
  EXPECT_EQ(CellText(ordered_json("o1")), "o1");
  EXPECT_EQ(CellText(ordered_json(true)), "true");
  EXPECT_EQ(CellText(ordered_json(nullptr)), "");
  EXPECT_EQ(CellText(ordered_json::parse("[1,2]")), "[1,2]");
}

}  // namespace
}  // namespace simrip
