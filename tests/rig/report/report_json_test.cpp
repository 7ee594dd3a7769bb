#include "rig/report/report_json.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rig/report/errors.h"

namespace rig::report {
namespace {

using Json = nlohmann::json;

Report sample_report() {
  Report r;
  r.clock = ClockMode::lockstep;
  r.metrics.map_mean_error_m = 0.04;
  r.metrics.map_lines = 12;
  r.metrics.mission_complete = true;
  set_times(r.metrics, 120.0, 30.0);
  r.wires = {{"scip", 1000, 200000, 50, 1, 2}, {"quad", 300, 400, 60, 0, 0}};
  r.criteria = {{"map_mean_error_m", CompareOp::less_equal, 0.10},
                {"mission_complete", CompareOp::equal, 1}};
  return r;
}

TEST(ReportJson, MetricsHaveExactlyTheContractedKeysInOrder) {
  const auto j = report_to_json(sample_report());
  const std::vector<std::string> expected{"map_mean_error_m",
                                          "map_max_error_m",
                                          "map_precision",
                                          "wall_recall",
                                          "double_lines",
                                          "map_lines",
                                          "heading_rms_deg",
                                          "heading_max_deg",
                                          "ate_rms_m",
                                          "final_position_error_m",
                                          "loop_closure_error_m",
                                          "collisions",
                                          "mission_complete",
                                          "sim_time_s",
                                          "wall_time_s",
                                          "real_time_factor",
                                          "slam_steps",
                                          "slam_step_us_max",
                                          "stop_timeouts",
                                          "map_lines_seen_through"};
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.at("metrics").items()) keys.push_back(k);
  EXPECT_EQ(keys, expected);
}

TEST(ReportJson, TopLevelHasTheVerdictClockAbortCriteriaMetricsAndWires) {
  const auto j = report_to_json(sample_report());
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"passed", "clock", "aborted", "abort_reason",
                                            "criteria", "metrics", "wires"}));
  EXPECT_EQ(j.at("passed"), true);
  EXPECT_EQ(j.at("clock"), "lockstep");
  EXPECT_EQ(j.at("aborted"), false);
  EXPECT_EQ(j.at("abort_reason"), "");
}

TEST(ReportJson, ValuesHaveTheirTypesAndUnmeasuredOnesAreNull) {
  const auto m = report_to_json(sample_report()).at("metrics");
  EXPECT_DOUBLE_EQ(m.at("map_mean_error_m").get<double>(), 0.04);
  EXPECT_TRUE(m.at("map_lines").is_number_integer());
  EXPECT_EQ(m.at("map_lines"), 12);
  EXPECT_TRUE(m.at("mission_complete").is_boolean());
  EXPECT_TRUE(m.at("loop_closure_error_m").is_null());
  EXPECT_TRUE(m.at("heading_rms_deg").is_null());
  EXPECT_DOUBLE_EQ(m.at("real_time_factor").get<double>(), 4.0);
}

TEST(ReportJson, CriteriaAreListedWithNameValueLimitOpAndVerdict) {
  Report r = sample_report();
  r.criteria.push_back({"loop_closure_error_m", CompareOp::less_equal, 0.5});
  const auto j = report_to_json(r);
  const auto& c = j.at("criteria");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].at("name"), "map_mean_error_m");
  EXPECT_DOUBLE_EQ(c[0].at("value").get<double>(), 0.04);
  EXPECT_DOUBLE_EQ(c[0].at("limit").get<double>(), 0.10);
  EXPECT_EQ(c[0].at("op"), "<=");
  EXPECT_EQ(c[0].at("passed"), true);
  EXPECT_TRUE(c[1].at("value").is_boolean());  // mission_complete keeps its type
  EXPECT_EQ(c[2].at("passed"), false);
  EXPECT_TRUE(c[2].at("value").is_null());
  EXPECT_NE(c[2].at("note").get<std::string>().find("no value"), std::string::npos);
  EXPECT_EQ(j.at("passed"), false);
  EXPECT_FALSE(report_passed(r));
}

TEST(ReportJson, AbortedRunNeverPasses) {
  Report r = sample_report();
  r.aborted = true;
  r.abort_reason = "SLAM board stopped answering";
  r.clock = ClockMode::wall;
  const auto j = report_to_json(r);
  EXPECT_EQ(j.at("passed"), false);
  EXPECT_EQ(j.at("aborted"), true);
  EXPECT_EQ(j.at("abort_reason"), "SLAM board stopped answering");
  EXPECT_EQ(j.at("clock"), "wall");
}

TEST(ReportJson, NoCriteriaPassesUnlessAborted) {
  Report r;
  EXPECT_TRUE(report_passed(r));
  r.aborted = true;
  EXPECT_FALSE(report_passed(r));
}

TEST(ReportJson, WiresAreKeyedByNameWithTheirCounters) {
  const auto w = report_to_json(sample_report()).at("wires");
  ASSERT_EQ(w.size(), 2u);
  const auto& scip = w.at("scip");
  EXPECT_EQ(scip.at("bytes_rig_to_board"), 1000);
  EXPECT_EQ(scip.at("bytes_board_to_rig"), 200000);
  EXPECT_EQ(scip.at("frames_good"), 50);
  EXPECT_EQ(scip.at("checksum_errors"), 1);
  EXPECT_EQ(scip.at("resyncs"), 2);
  EXPECT_EQ(w.at("quad").at("frames_good"), 60);
}

TEST(ReportJson, DuplicateWireNamesAreRejected) {
  Report r = sample_report();
  r.wires.push_back({"scip", 1, 1, 1, 0, 0});
  EXPECT_THROW(report_to_json(r), ReportInputError);
}

TEST(ReportJson, WrittenFileParsesBackToTheSameDocument) {
  const auto dir = std::filesystem::path(ICAM_BINARY_DIR) / "report_json_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "report.json";
  write_report_json(path, sample_report());
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(Json::parse(text.str()), Json::parse(report_to_string(sample_report())));
  EXPECT_EQ(text.str().back(), '\n');
}

}  // namespace
}  // namespace rig::report
