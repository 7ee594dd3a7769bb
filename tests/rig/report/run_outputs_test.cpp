#include "rig/report/run_outputs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "figure_run.h"
#include "rig/report/board_frame.h"
#include "rig/report/errors.h"
#include "rig/report/geometry.h"

namespace rig::report {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The ring flown by a board that mapped and tracked perfectly, started at (2, 2) facing +y:
// its frame is the world turned by 90 degrees. board x = world y - 2, board y = 2 - world x.
RunRecord quarter_turn_perfect_run() {
  RunRecord r;
  r.plan = test::ring_plan();
  r.start = {2.0, 2.0, kPi / 2};
  for (const MapLine& w : test::ring_perfect_lines()) {
    if (w.axis == Axis::x)  // y = c, x from a to b -> board x = c - 2 const, board y = 2 - x
      r.board_lines.push_back({w.id, Axis::y, w.offset_m - 2.0, 2.0 - w.from_m, 2.0 - w.to_m});
    else  // x = c, y from a to b -> board y = 2 - c const, board x = y - 2
      r.board_lines.push_back({w.id, Axis::x, 2.0 - w.offset_m, w.from_m - 2.0, w.to_m - 2.0});
  }
  r.true_path = test::ring_path();
  for (const PathSample& p : test::every_nth(r.true_path, 10))
    r.board_estimate.push_back(
        {p.t_s, p.y_m - 2.0, 2.0 - p.x_m, wrap_angle_rad(p.yaw_rad - kPi / 2)});
  return r;
}

TEST(ReportRunRecord, BoardFrameOutputIsPlacedByTheStartPoseBeforeScoring) {
  const ScoredRun s = score_run(quarter_turn_perfect_run());
  EXPECT_NEAR(s.map_metrics.map_mean_error_m, 0.0, 1e-9);
  EXPECT_NEAR(s.map_metrics.map_max_error_m, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.map_metrics.map_precision, 1.0);
  EXPECT_DOUBLE_EQ(s.map_metrics.wall_recall, 1.0);
  EXPECT_NEAR(s.path_metrics.ate_rms_m, 0.0, 1e-9);
  EXPECT_NEAR(s.path_metrics.heading_max_deg, 0.0, 1e-9);
  EXPECT_NEAR(s.path_metrics.loop_closure_error_m, 0.0, 1e-9);
}

TEST(ReportRunRecord, WrongStartPoseShowsUpAsErrorNotAlignedAway) {
  RunRecord r = quarter_turn_perfect_run();
  r.start.x_m += 0.05;  // the rig placed the board 5 cm off
  const ScoredRun s = score_run(r);
  EXPECT_NEAR(s.path_metrics.ate_rms_m, 0.05, 1e-9);
  // y walls (2 x 12 m + 2 x 4 m) move by 5 cm, x walls slide along themselves.
  EXPECT_NEAR(s.map_metrics.map_mean_error_m, 0.05 * 32.0 / test::kRingWallLength_m, 1e-9);
}

TEST(ReportRunRecord, EstimateRunningBackwardsCostsOnlyThePathMetrics) {
  RunRecord r = quarter_turn_perfect_run();
  ASSERT_GE(r.board_estimate.size(), 3u);
  std::swap(r.board_estimate[1].t_s, r.board_estimate[2].t_s);  // time decreases at sample 2
  const ScoredRun s = score_run(r);
  EXPECT_NE(s.path_error.find("estimated path: time decreases at sample 2"), std::string::npos)
      << s.path_error;
  EXPECT_EQ(s.map_error, "");
  EXPECT_DOUBLE_EQ(s.map_metrics.map_precision, 1.0);
  RunMetrics m;
  set_scored_metrics(m, s);
  EXPECT_DOUBLE_EQ(m.map_precision, 1.0);
  EXPECT_EQ(m.map_lines, static_cast<std::int64_t>(r.board_lines.size()));
  EXPECT_TRUE(std::isnan(m.ate_rms_m));
  EXPECT_TRUE(std::isnan(m.heading_rms_deg));
  EXPECT_TRUE(std::isnan(m.loop_closure_error_m));
}

TEST(ReportRunRecord, NonFiniteMapLineCostsOnlyTheMapMetrics) {
  RunRecord r = quarter_turn_perfect_run();
  r.board_lines.push_back({77, Axis::x, std::nan(""), 0.0, 1.0});
  const ScoredRun s = score_run(r);
  EXPECT_NE(s.map_error.find("map line 77"), std::string::npos) << s.map_error;
  EXPECT_EQ(s.path_error, "");
  RunMetrics m;
  set_scored_metrics(m, s);
  EXPECT_TRUE(std::isnan(m.map_mean_error_m));
  EXPECT_TRUE(std::isnan(m.map_precision));
  EXPECT_EQ(m.map_lines, 0);  // unmeasured: the run's default, not a count of a map not scored
  EXPECT_NEAR(m.ate_rms_m, 0.0, 1e-9);
}

TEST(ReportRunOutputs, WritesEveryFileAndTheyAgree) {
  const RunRecord record = test::figure_run();
  const ScoredRun scored = score_run(record);
  Report report;
  set_scored_metrics(report.metrics, scored);
  report.criteria = {{"map_mean_error_m", CompareOp::less_equal, 0.1},
                     {"double_lines", CompareOp::equal, 0}};
  // Into the build folder, where a person can look at the figure.
  const fs::path dir = fs::path(ICAM_BINARY_DIR) / "report_figure_run";
  fs::remove_all(dir);
  RunOutputOptions o;
  o.svg.title = "ring corridor (test fixture)";
  write_run_outputs(dir, record, scored, report, o);
  for (const char* f : {"map.svg", "map.pgm", "map.yaml", "map_lines.csv", "report.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const auto j = nlohmann::json::parse(read(dir / "report.json"));
  EXPECT_EQ(j.at("metrics").at("map_lines"), 11);
  EXPECT_EQ(j.at("metrics").at("double_lines"), 1);
  EXPECT_EQ(j.at("passed"), false);  // the double line fails the second criterion
  const std::string csv = read(dir / "map_lines.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 12);
  EXPECT_EQ(read(dir / "map.pgm").substr(0, 2), "P5");
}

TEST(ReportRunOutputs, ReportIsWrittenEvenWhenTheMapCannotBe) {
  RunRecord record = test::figure_run();
  record.board_lines.push_back({99, Axis::x, 40000.0, 0.0, 1.0});  // a corrupted line
  const ScoredRun scored = score_run(record);
  Report report;
  set_scored_metrics(report.metrics, scored);
  const fs::path dir = fs::path(ICAM_BINARY_DIR) / "report_corrupt_run";
  fs::remove_all(dir);
  try {
    write_run_outputs(dir, record, scored, report);
    FAIL() << "expected ReportWriteError";
  } catch (const ReportWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("map.pgm/.yaml"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(dir / "report.json"));
  EXPECT_TRUE(fs::exists(dir / "map.svg"));
  EXPECT_TRUE(fs::exists(dir / "map_lines.csv"));
  EXPECT_FALSE(fs::exists(dir / "map.pgm"));
}

TEST(ReportRunOutputs, MissedWallsAreDrawnOnlyWhenAskedFor) {
  const RunRecord record = test::figure_run();
  const ScoredRun scored = score_run(record);
  Report report;
  set_scored_metrics(report.metrics, scored);
  const fs::path dir = fs::path(ICAM_BINARY_DIR) / "report_missed_run";
  write_run_outputs(dir, record, scored, report);
  EXPECT_EQ(read(dir / "map.svg").find("<g id=\"missed\""), std::string::npos);
  RunOutputOptions o;
  o.show_missed_walls = true;
  write_run_outputs(dir, record, scored, report, o);
  const std::string svg = read(dir / "map.svg");
  EXPECT_NE(svg.find("<g id=\"missed\""), std::string::npos);
  EXPECT_NE(svg.find("seen but not mapped"), std::string::npos);
}

TEST(ReportRunOutputs, CaptionStatesTheKeyNumbersAndDashesForUnmeasured) {
  RunMetrics m;
  m.map_mean_error_m = 0.0312;
  m.map_max_error_m = 0.15;
  m.map_precision = 0.934;
  m.wall_recall = 0.951;
  m.double_lines = 1;
  m.map_lines = 14;
  m.ate_rms_m = 0.17;
  m.heading_rms_deg = 1.24;
  EXPECT_EQ(
      metrics_caption(m),
      (std::vector<std::string>{"map: 14 lines, 1 double line, error 0.031 m mean / 0.150 m max",
                                "map: precision 0.93, wall recall 0.95",
                                "path: ATE 0.17 m RMS, heading 1.2 deg RMS, loop closure -"}));
}

TEST(ReportRunOutputs, FigureCarriesTheCaption) {
  const RunRecord record = test::figure_run();
  const ScoredRun scored = score_run(record);
  Report report;
  set_scored_metrics(report.metrics, scored);
  const fs::path dir = fs::path(ICAM_BINARY_DIR) / "report_caption_run";
  write_run_outputs(dir, record, scored, report);
  const std::string svg = read(dir / "map.svg");
  EXPECT_NE(svg.find("<g id=\"caption\">"), std::string::npos);
  for (const std::string& line : metrics_caption(report.metrics))
    EXPECT_NE(svg.find(line), std::string::npos) << line;
}

TEST(ReportRunOutputs, FigureHasNoCaptionWhenNotAskedFor) {
  const RunRecord record = test::figure_run();
  const ScoredRun scored = score_run(record);
  Report report;
  set_scored_metrics(report.metrics, scored);
  const fs::path dir = fs::path(ICAM_BINARY_DIR) / "report_no_caption_run";
  RunOutputOptions o;
  o.svg.title = "ring corridor (no caption)";
  o.caption_metrics = false;
  write_run_outputs(dir, record, scored, report, o);
  const std::string svg = read(dir / "map.svg");
  EXPECT_EQ(svg.find("<g id=\"caption\">"), std::string::npos);
  EXPECT_EQ(svg.find(metrics_caption(report.metrics).front()), std::string::npos);
  EXPECT_NE(svg.find("ring corridor (no caption)"), std::string::npos);
}

}  // namespace
}  // namespace rig::report
