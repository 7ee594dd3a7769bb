// Lockstep is deterministic: the same scenario with the same seed twice gives the same bytes
// on every wire (as captured, at the same simulated times) and the same ground truth; another
// seed gives other bytes (so the comparison can fail).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "tests/rig/transport/pcapng_reader.h"
#include "tests/support/run_folder.h"

namespace {

namespace fs = std::filesystem;
using rig::transport::testing::le16;
using rig::transport::testing::read_pcapng;

using icam_test::slurp;

fs::path run_room(const std::string& name, int seed) {
  const fs::path out = fs::path(ICAM_BINARY_DIR) / "determinism_runs" / name;
  fs::remove_all(out);
  fs::create_directories(out.parent_path());
  const std::string cmd = std::string(ICAM_BINARY_DIR) + "/rig/cli/benchrig run " + ICAM_SOURCE_DIR +
                          "/fixtures/scenarios/room.yaml --quiet --seed " + std::to_string(seed) + " --out " +
                          out.string() + " > " + out.string() + ".log 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_NE(rc, -1);
  return out;
}

// Each wire's bytes per direction, concatenated. How the rig's reads happen to chunk the
// bytes into capture records depends on the kernel, so records are not compared one by one;
// the bytes, in order, must be the same.
std::string wire_streams(const fs::path& capture) {
  const auto file = read_pcapng(capture.string());
  std::map<std::pair<uint32_t, int>, std::string> streams;
  for (const auto& p : file.packets) {
    const std::size_t header = le16(p.data, 2);
    streams[{p.interface_id, static_cast<int>(p.data.at(1))}] += p.data.substr(header);
  }
  std::string out;
  for (const auto& [key, bytes] : streams) {
    out += std::to_string(key.first) + "/" + std::to_string(key.second) + ":" + std::to_string(bytes.size()) + ":";
    // Telemetry from the board (interface 2, board -> rig) carries the SLAM step's measured
    // CPU time (SlamStats.cycle_time_us): real time, not simulated, so it differs from run to
    // run by design. Its frames have fixed sizes, so its length must still match.
    if (!(key.first == 2 && key.second == 1)) out += bytes;
    out += "\n";
  }
  return out;
}

TEST(Determinism, SameSeedSameBytesOnEveryWireAndSameGroundTruth) {
  const auto a = run_room("a", 7);
  const auto b = run_room("b", 7);
  const auto c = run_room("c", 8);
  const std::string truth_a = slurp(a / "ground_truth.csv");
  ASSERT_GT(truth_a.size(), 1000u) << "run a produced no ground truth; see " << a << ".log";
  // The runs must have flown (a firmware that never takes off is trivially deterministic).
  ASSERT_NE(slurp(a / "events.jsonl").find("\"mission_complete\""), std::string::npos) << "see " << a;
  EXPECT_TRUE(truth_a == slurp(b / "ground_truth.csv")) << "ground truth differs between two runs with seed 7";
  const std::string wires_a = wire_streams(a / "wires.pcapng");
  ASSERT_GT(wires_a.size(), 10000u);
  EXPECT_TRUE(wires_a == wire_streams(b / "wires.pcapng")) << "the wires differ between two runs with seed 7";
  EXPECT_TRUE(slurp(a / "board_pose.csv") == slurp(b / "board_pose.csv")) << "the board poses differ";
  // Another seed: another flight (noise, disturbances), other bytes.
  EXPECT_FALSE(truth_a == slurp(c / "ground_truth.csv")) << "seed 8 flew exactly as seed 7";
  EXPECT_FALSE(wires_a == wire_streams(c / "wires.pcapng"));
}

}  // namespace
