// Nothing lost: a run killed mid-way (the rig by SIGINT or SIGTERM, the firmware by SIGKILL)
// leaves a complete run folder up to that moment, and report.json says aborted and why.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "tests/support/run_folder.h"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const fs::path kBenchrig = BENCHRIG_PATH;
const fs::path kScenario = fs::path(ICAM_SOURCE_DIR) / "fixtures/scenarios/exp1.yaml";

using icam_test::slurp;

using icam_test::read_events;

pid_t start_run(const fs::path& out) {
  fs::remove_all(out);
  const pid_t pid = fork();
  if (pid == 0) {
    execl(kBenchrig.c_str(), kBenchrig.c_str(), "run", kScenario.c_str(), "--out", out.c_str(), "--quiet",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Waits until the run has flown a while (an interim report.json is written every 5 s of
// simulated time, and the truth file has grown).
bool wait_until_flying(const fs::path& out, pid_t pid) {
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (std::chrono::steady_clock::now() < deadline) {
    int status;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    if (fs::exists(out / "report.json") && fs::exists(out / "ground_truth.csv") &&
        fs::file_size(out / "ground_truth.csv") > 20000)
      return true;
    std::this_thread::sleep_for(50ms);
  }
  return false;
}

int wait_exit(pid_t pid) {
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(20ms);
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

void expect_complete_record(const fs::path& out, const std::string& reason_part) {
  for (const char* f : {"run.json", "scenario.yaml", "events.jsonl", "ground_truth.csv", "board_pose.csv",
                        "wires.pcapng", "report.json", "map.svg"})
    EXPECT_TRUE(fs::exists(out / f)) << f << " missing in " << out;
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  ASSERT_TRUE(report.contains("aborted")) << report.dump();
  EXPECT_TRUE(report["aborted"].get<bool>()) << report.dump();
  const std::string reason = report.value("abort_reason", "");
  EXPECT_NE(reason.find(reason_part), std::string::npos) << "abort_reason: " << reason;
  EXPECT_EQ(reason.find("in progress"), std::string::npos) << "the final report, not an interim one: " << reason;
  const auto ev = read_events(out);
  ASSERT_FALSE(ev.empty());
  EXPECT_EQ(ev.front().value("kind", ""), "run_start") << ev.front().dump();
  EXPECT_EQ(ev.back().value("kind", ""), "run_end") << ev.back().dump();
  // The truth is complete up to the end: its last line is whole and near the run's end.
  const std::string truth = slurp(out / "ground_truth.csv");
  ASSERT_FALSE(truth.empty());
  EXPECT_EQ(truth.back(), '\n');
  const auto sim = report["metrics"].value("sim_time_s", 0.0);
  EXPECT_GT(sim, 1.0);
  const auto last_line_start = truth.rfind('\n', truth.size() - 2) + 1;
  const double last_t = std::stod(truth.substr(last_line_start));
  EXPECT_NEAR(last_t, sim, 0.5);
}

TEST(Kill, RigSigintLeavesACompleteRecord) {
  const fs::path out = fs::temp_directory_path() / ("icam_kill_int_" + std::to_string(getpid()));
  const pid_t pid = start_run(out);
  ASSERT_TRUE(wait_until_flying(out, pid));
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 3);
  expect_complete_record(out, "SIGINT");
}

TEST(Kill, RigSigtermLeavesACompleteRecord) {
  const fs::path out = fs::temp_directory_path() / ("icam_kill_term_" + std::to_string(getpid()));
  const pid_t pid = start_run(out);
  ASSERT_TRUE(wait_until_flying(out, pid));
  kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid), 3);
  expect_complete_record(out, "SIGTERM");
}

TEST(Kill, FirmwareSigkillIsReportedAndRecorded) {
  const fs::path out = fs::temp_directory_path() / ("icam_kill_fw_" + std::to_string(getpid()));
  const pid_t pid = start_run(out);
  ASSERT_TRUE(wait_until_flying(out, pid));
  pid_t fw = -1;
  for (const auto& e : read_events(out))
    if (e.value("kind", "") == "firmware_start") fw = e["pid"].get<pid_t>();
  ASSERT_GT(fw, 0) << "events.jsonl names the firmware's pid";
  kill(fw, SIGKILL);
  EXPECT_EQ(wait_exit(pid), 3);
  expect_complete_record(out, "icam-host");
}

}  // namespace
