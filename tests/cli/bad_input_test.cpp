// Bad command lines and bad scenario files: each answered with exit code 2 (rig/cli
// exit_codes.h) and a message that names the problem and where it is (the option, or the
// file:line and key). The scenario cases start from a valid base (the first test proves it
// loads) and change one thing each.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kBenchrig = BENCHRIG_PATH;

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

Result run(const std::string& args) {
  const std::string cmd = "'" + kBenchrig.string() + "' " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

fs::path temp_dir() {
  static fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("icam_bad_input_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// The base scenario (lines numbered as the cases refer to them).
const std::vector<std::string> kBase{
    "name: t",                                             // 1
    "seed: 1",                                             // 2
    "time_limit_s: 100",                                   // 3
    "world:",                                              // 4
    "  name: w",                                           // 5
    "  walls:",                                            // 6
    "    - {from_m: [-5, 3], to_m: [5, 3]}",               // 7
    "  start: {position_m: [0, 0], yaw_deg: 0}",           // 8
    "mission:",                                            // 9
    "  end: {kind: time, after_s: 50}",                    // 10
    "pass_criteria: []",                                   // 11
};

fs::path write_case(const std::string& name, int line, const std::string& with, const std::string& append) {
  std::vector<std::string> lines = kBase;
  if (line > 0) lines[line - 1] = with;
  const fs::path p = temp_dir() / (name + ".yaml");
  std::ofstream out(p);
  for (const auto& l : lines) out << l << "\n";
  if (!append.empty()) out << append << "\n";
  return p;
}

struct ScenarioCase {
  const char* name;
  int line;                  // replace this base line (0: none)
  std::string with;
  std::string append;        // lines added after line 11
  std::vector<std::string> expected;  // each must appear in the output
};

const std::vector<ScenarioCase> kScenarioCases{
    {"unknown_top_key", 0, "", "colour: red", {":12:", "colour"}},
    {"missing_name", 1, "description: no name", "", {"name"}},
    {"seed_not_a_number", 2, "seed: abc", "", {":2:", "seed"}},
    {"time_limit_negative", 3, "time_limit_s: -1", "", {":3:", "time_limit_s"}},
    {"wall_height_text", 7, "    - {from_m: [-5, 3], to_m: [5, 3], height_m: abc}", "", {":7:", "height_m"}},
    {"wall_zero_length", 7, "    - {from_m: [1, 3], to_m: [1, 3]}", "", {":7:", "walls[0]"}},
    {"bad_material", 7, "    - {from_m: [-5, 3], to_m: [5, 3], material: velvet}", "", {":7:", "velvet"}},
    {"yaml_syntax", 8, "  start: {position_m: [0, 0], yaw_deg: 0", "", {":"}},
    {"duplicate_key", 0, "", "seed: 2", {":12:", "seed"}},
    {"bad_end_kind", 10, "  end: {kind: forever}", "", {":10:", "kind"}},
    {"criterion_bad_op", 11, "pass_criteria: [{metric: collisions, op: \"<>\", limit: 0}]", "", {":11:", "op"}},
    {"bit_rate_not_allowed", 0, "", "bit_rates: {laser: 12345}", {":12:", "bit_rates.laser"}},
    {"fault_unknown_kind", 0, "", "faults:\n  - {t_s: 5, target: laser, kind: explode}", {":13:", "unknown fault kind 'explode'"}},
    {"fault_unknown_target", 0, "", "faults:\n  - {t_s: 5, target: moon, kind: stall}", {":13:", "unknown fault target 'moon'"}},
    {"fault_wrong_target", 0, "", "faults:\n  - {t_s: 5, target: telemetry, kind: stream_stop, params: {after_scans: 3}}",
     {":13:", "applies to laser"}},
    {"fault_rate_out_of_range", 0, "", "faults:\n  - {t_s: 5, target: vehicle, kind: byte_errors, params: {rate: 2}}",
     {":13:", "params.rate"}},
    {"fault_missing_param", 0, "", "faults:\n  - {t_s: 5, target: laser, kind: byte_errors}", {":13:", "needs parameter 'rate'"}},
    {"fault_unknown_param", 0, "", "faults:\n  - {t_s: 5, target: laser, kind: stall, params: {speed: 3}}",
     {":13:", "unknown parameter"}},
    {"fault_bad_direction", 0, "", "faults:\n  - {t_s: 5, target: laser, kind: stall, params: {direction: up}}",
     {":13:", "direction"}},
    {"fault_after_time_limit", 0, "", "faults:\n  - {t_s: 200, target: laser, kind: cable_pull}", {":13:", "t_s"}},
    {"fault_bad_status", 0, "", "faults:\n  - {t_s: 5, target: laser, kind: error_code, params: {command: MD, status: \"0EE\"}}",
     {":13:", "status"}},
    {"ports_udp_laser", 0, "", "ports: {laser: \"udp:5600\"}", {":12:", "only the telemetry"}},
    {"ports_unknown_wire", 0, "", "ports: {gps: /dev/ttyUSB3}", {":12:", "gps"}},
    {"fault_rate_and_count", 0, "", "faults:\n  - {t_s: 5, target: laser, kind: drop_bytes, params: {rate: 0.1, count: 3}}",
     {":13:", "exactly one"}},
};

TEST(BadInput, TheBaseScenarioIsValid) {
  // A valid file gets past loading: the run starts (and is cut short by a missing firmware).
  const fs::path p = write_case("base", 0, "", "");
  const Result r = run("run '" + p.string() + "' --quiet --icam-host /nonexistent/icam-host --out '" +
                       (temp_dir() / "base_run").string() + "'");
  EXPECT_NE(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/icam-host"), std::string::npos) << r.output;
}

class ScenarioFile : public ::testing::TestWithParam<ScenarioCase> {};

TEST_P(ScenarioFile, IsRefusedWithExitTwoAndWhere) {
  const ScenarioCase& c = GetParam();
  const fs::path p = write_case(c.name, c.line, c.with, c.append);
  const Result r = run("run '" + p.string() + "' --quiet --out '" + (temp_dir() / (std::string(c.name) + "_run")).string() + "'");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(p.filename().string()), std::string::npos) << "the message names the file: " << r.output;
  for (const auto& e : c.expected) EXPECT_NE(r.output.find(e), std::string::npos) << "expected '" << e << "' in: " << r.output;
}

INSTANTIATE_TEST_SUITE_P(Table, ScenarioFile, ::testing::ValuesIn(kScenarioCases),
                         [](const auto& case_info) { return std::string(case_info.param.name); });

struct CommandCase {
  const char* name;
  std::string args;  // SCENARIO is replaced by a valid scenario file
  std::vector<std::string> expected;
};

const std::vector<CommandCase> kCommandCases{
    {"no_subcommand", "", {"subcommand"}},
    // CLI11 answers an unknown subcommand with "A subcommand is required" (it does not name
    // 'fly'): exit 2, but the message could be better (rig/cli/benchrig_main.cpp).
    {"unknown_subcommand", "fly SCENARIO", {"subcommand"}},
    {"run_without_scenario", "run", {"scenario"}},
    {"scenario_missing", "run /no/such/file.yaml", {"/no/such/file.yaml"}},
    {"unknown_option", "run SCENARIO --colour red", {"--colour"}},
    {"bad_target", "run SCENARIO --target moon", {"--target", "moon"}},
    {"tick_zero", "run SCENARIO --tick-ms 0", {"--tick-ms"}},
    {"tick_text", "run SCENARIO --tick-ms fast", {"--tick-ms", "fast"}},
    {"tick_too_long", "run SCENARIO --tick-ms 1000", {"--tick-ms"}},
    {"seed_text", "run SCENARIO --seed abc", {"--seed", "abc"}},
    {"option_without_value", "run SCENARIO --out", {"--out"}},
    // --target serial: every port named, each one openable as a serial port.
    {"serial_without_ports", "run SCENARIO --target serial", {"--target serial needs", "laser", "--laser-port"}},
    {"serial_one_port_missing", "run SCENARIO --target serial --laser-port /dev/ttyNOPE0 --telemetry-port udp:0",
     {"vehicle", "--vehicle-port"}},
    {"serial_port_does_not_exist",
     "run SCENARIO --target serial --laser-port /dev/ttyNOPE0 --vehicle-port /dev/ttyNOPE1 --telemetry-port udp:0",
     {"/dev/ttyNOPE0", "does not exist"}},
    {"serial_port_not_a_tty",
     "run SCENARIO --target serial --laser-port /dev/null --vehicle-port /dev/ttyNOPE1 --telemetry-port udp:0",
     {"/dev/null", "serial port"}},
    {"serial_port_a_plain_file",
     "run SCENARIO --target serial --laser-port SCENARIO --vehicle-port /dev/ttyNOPE1 --telemetry-port udp:0",
     {"not a character device"}},
    {"serial_same_port_twice",
     "run SCENARIO --target serial --laser-port /dev/ttyUSB7 --vehicle-port /dev/ttyUSB7 --telemetry-port udp:0",
     {"/dev/ttyUSB7", "--vehicle-port", "already uses"}},
    {"udp_on_the_laser", "run SCENARIO --target external --laser-port udp:5600", {"--laser-port", "only the telemetry"}},
    {"udp_bad_port", "run SCENARIO --target external --telemetry udp:127.0.0.1:99999", {"udp:127.0.0.1:99999", "0..65535"}},
    {"udp_bad_host", "run SCENARIO --target external --telemetry udp:nowhere.invalid:5600", {"nowhere.invalid", "IP address"}},
    {"port_for_host_target", "run SCENARIO --vehicle-port /tmp/vehicle", {"--vehicle-port", "--target external or serial"}},
    {"pty_in_a_missing_folder", "run SCENARIO --target external --laser-port /no/such/dir/laser", {"--laser-port", "/no/such/dir"}},
    {"baud_not_allowed", "run SCENARIO --target external --vehicle-baud 12345", {"--vehicle-baud", "12345"}},
    {"wait_zero", "run SCENARIO --target external --wait-s 0", {"--wait-s"}},
};

class CommandLine : public ::testing::TestWithParam<CommandCase> {};

TEST_P(CommandLine, IsRefusedWithExitTwoAndWhat) {
  const CommandCase& c = GetParam();
  std::string args = c.args;
  const fs::path scenario = write_case("cli_base", 0, "", "");
  for (auto at = args.find("SCENARIO"); at != std::string::npos; at = args.find("SCENARIO"))
    args.replace(at, 8, "'" + scenario.string() + "'");
  const Result r = run(args);
  EXPECT_EQ(r.code, 2) << r.output;
  for (const auto& e : c.expected) EXPECT_NE(r.output.find(e), std::string::npos) << "expected '" << e << "' in: " << r.output;
}

INSTANTIATE_TEST_SUITE_P(Table, CommandLine, ::testing::ValuesIn(kCommandCases),
                         [](const auto& case_info) { return std::string(case_info.param.name); });

}  // namespace
