// The bit-rate search and SS against the scripted sensor, over a fake UART that garbles (or
// drops) every byte sent at one rate and sampled at another, as the rig's twin does. The
// client is configured for 115200 (the SLAM board's URG-04LX rate); scip2.md: the URG-04LX
// powers up at 19200, SS moves it, and a client tries the rates until QT is answered.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/target/drivers/scip/scip_bench.h"

namespace icam::test {
namespace {

using drivers::ScipClientState;
using drivers::ScipFault;
using Lines = std::vector<std::string>;
using Rates = std::vector<uint32_t>;

const std::string kUrgMd = "MD0044072504100";  // AMIN..AMAX, cluster 4, interval 1, unlimited

ScriptedSensor::Options urg(uint32_t rate_bps, bool scip11 = false) {
  ScriptedSensor::Options opt;
  opt.pp_reply = wire::kPpUrg04lx;
  opt.motor_period_ms = 100;  // 600 rpm
  opt.bit_rate_bps = rate_bps;
  opt.scip11 = scip11;
  return opt;
}

drivers::ScipClientParams urg_params() {
  drivers::ScipClientParams p = slam_params();
  p.model = drivers::ScipModel::kUrg04lx;
  p.interval = 1;  // 2 x 100 ms: 5 scans/s
  return p;
}

// The sensor's lines heard after t_ms that are clean SCIP text: at a wrong rate it hears
// garbage lines too, which no check here is about.
Lines clean_commands_after(const ScriptedSensor& s, uint32_t t_ms) {
  Lines out;
  for (const auto& c : s.commands) {
    if (c.first <= t_ms) continue;
    bool clean = true;
    for (unsigned char ch : c.second) clean = clean && ch >= 0x20 && ch <= 0x7E;
    if (clean) out.push_back(c.second);
  }
  return out;
}

template <typename V>
V tail(const V& v, size_t n) {
  return v.size() < n ? v : V(v.end() - static_cast<long>(n), v.end());
}

TEST(ScipClientBitRate, Urg04lxAtPowerUpIsFoundAt19200AndMovedTo115200) {
  ScipBench bench(urg(19200, /*scip11=*/true), urg_params());
  ASSERT_TRUE(bench.run_until_scans(3, 5000));
  // 115200 (start-up) unanswered; 19200, the first listed rate, answers; after SS, 115200.
  EXPECT_EQ(bench.uart.rates_set, (Rates{115200, 19200, 115200}));
  // (The probe's empty line ends the garbage line the sensor heard at 115200.)
  EXPECT_EQ(clean_commands_after(*bench.sensor, 0),
            (Lines{"QT", "SCIP2.0", "QT", "SS115200", "PP", kUrgMd}));
  EXPECT_EQ(bench.sensor->bit_rate_bps(), 115200u);
  EXPECT_EQ(bench.client->uart_bit_rate_bps(), 115200u);
  const auto& c = bench.counters();
  EXPECT_EQ(c.bit_rate_probes, 1u);
  EXPECT_EQ(c.bit_rate_found_bps, 19200u);
  EXPECT_EQ(c.bit_rate_changes, 1u);
  EXPECT_EQ(c.bit_rate_refusals, 0u);
  EXPECT_EQ(c.bit_rate_sweeps, 0u);
  EXPECT_EQ(c.timeouts, 1u);  // QT at 115200
  EXPECT_EQ(c.reconnects, 0u);
  // The blocks came at 115200: 171 values of 3 characters in about 47 ms, not 280 ms.
  EXPECT_EQ(bench.scans[0].ranges_mm.size(), 171u);
  EXPECT_EQ(bench.client->state(), ScipClientState::kStreaming);
  // Flush 140, QT 140 unanswered, E, SCIP2.0, QT, drain 60, SS, settle 60, PP, MD, a turn.
  EXPECT_LT(bench.scans[0].published_ms - 1000u, 1200u);
}

TEST(ScipClientBitRate, SensorAlreadyAtTheConfiguredRateGetsNoSs) {
  ScipBench bench(urg(115200), urg_params());
  ASSERT_TRUE(bench.run_until_scans(2, 3000));
  EXPECT_EQ(clean_commands_after(*bench.sensor, 0), (Lines{"", "QT", "PP", kUrgMd}));
  EXPECT_EQ(bench.uart.rates_set, (Rates{115200}));
  EXPECT_EQ(bench.counters().bit_rate_probes, 0u);
  EXPECT_EQ(bench.counters().bit_rate_found_bps, 115200u);
  EXPECT_EQ(bench.counters().bit_rate_changes, 0u);
}

// scip-client conformance step 6: another program moves the sensor (here: still streaming,
// the harder case: the client meets a stream of garbage, not silence).
TEST(ScipClientBitRate, SensorMovedBehindItsBackWhileStreamingIsFoundAgain) {
  ScipBench bench(urg(115200), urg_params());
  ASSERT_TRUE(bench.run_until_scans(3, 3000));
  const uint32_t moved_ms = bench.clock.true_ms();
  const size_t before = bench.scans.size();
  bench.sensor->move_rate(57600);
  ASSERT_TRUE(bench.run_until_scans(before + 2, 8000));
  const uint32_t back_ms = bench.scans[before].published_ms;
  // The stall (3 periods, 600 ms), QT, then the search: 115200 (garbage), 19200, 38400,
  // 57600 (answers), SS115200.
  EXPECT_EQ(tail(bench.uart.rates_set, 5), (Rates{115200, 19200, 38400, 57600, 115200}));
  EXPECT_EQ(tail(clean_commands_after(*bench.sensor, moved_ms), 4),
            (Lines{"QT", "SS115200", "PP", kUrgMd}));
  EXPECT_EQ(bench.sensor->bit_rate_bps(), 115200u);
  const auto& c = bench.counters();
  EXPECT_EQ(c.bit_rate_probes, 3u);
  EXPECT_EQ(c.bit_rate_found_bps, 57600u);
  EXPECT_EQ(c.bit_rate_changes, 1u);
  EXPECT_EQ(c.stalls, 1u);
  EXPECT_EQ(c.reconnects, 1u);
  EXPECT_GT(c.malformed_bytes, 0u);  // the garbage was seen (and counted) as such
  // Garbage gives a rate up after 8 bad bytes, not the 600 ms probe time-out.
  EXPECT_LT(back_ms - moved_ms, 3000u);
}

// The first QT is lost (the line was dead) while the sensor's old stream runs on at the
// right rate: clean SCIP text means the rate is right, so QT is asked again at it instead of
// the search moving away from the sensor.
TEST(ScipClientBitRate, CleanTextAtTheProbedRateKeepsTheRate) {
  ScriptedSensor::Options opt = urg(115200);
  opt.old_stream = "MD0044072501000";  // another program's request, cluster 1
  ScipBench bench(opt, urg_params());
  bench.sensor->dead_from_ms = 0;
  bench.sensor->dead_until_ms = 1150;  // the flush ends at about 1140: QT goes out dead
  ASSERT_TRUE(bench.run_until_scans(2, 4000));
  EXPECT_EQ(bench.uart.rates_set, (Rates{115200}));
  EXPECT_EQ(bench.counters().bit_rate_probes, 0u);
  EXPECT_EQ(bench.counters().timeouts, 1u);
  EXPECT_EQ(tail(clean_commands_after(*bench.sensor, 1150), 3), (Lines{"QT", "PP", kUrgMd}));
}

TEST(ScipClientBitRate, SearchWorksByteByByteInATenMillisecondLoop) {
  ScipBench bench(urg(19200, /*scip11=*/true), urg_params(), /*step_ms=*/10);
  bench.uart.max_bytes_per_read = 1;
  ASSERT_TRUE(bench.run_until_scans(3, 6000));
  EXPECT_EQ(bench.sensor->bit_rate_bps(), 115200u);
  EXPECT_EQ(bench.counters().bit_rate_changes, 1u);
  EXPECT_EQ(bench.counters().bit_rate_found_bps, 19200u);
}

// A sensor that never answers: every rate is tried in turn, each given up after the 140 ms
// reply time-out, then the connect starts over at the configured rate.
TEST(ScipClientBitRate, SilentSensorSweepsEveryRateThenStartsOver) {
  ScipBench bench(urg(19200), urg_params());
  bench.sensor->dead_from_ms = 0;
  bench.sensor->dead_until_ms = 1u << 30;
  ASSERT_TRUE(bench.run_until([&] { return bench.counters().bit_rate_sweeps >= 2; }, 5000));
  const Rates sweep{115200, 19200, 38400, 57600, 250000, 500000, 750000};
  ASSERT_GE(bench.uart.rates_set.size(), 2 * sweep.size());
  EXPECT_EQ(Rates(bench.uart.rates_set.begin(), bench.uart.rates_set.begin() + 7), sweep);
  EXPECT_EQ(Rates(bench.uart.rates_set.begin() + 7, bench.uart.rates_set.begin() + 14), sweep);
  EXPECT_EQ(bench.counters().bit_rate_probes, 12u);  // 6 other rates, twice
  EXPECT_EQ(bench.client->last_fault(), ScipFault::kNoBitRate);
  EXPECT_EQ(bench.client->state(), ScipClientState::kConnecting);
  // One sweep: flush 140 + 7 x 140 ms of unanswered QT (plus the 1 ms loop's slack).
  EXPECT_LT(bench.clock.true_ms() - 1000u, 2 * (140u + 7u * 140u) + 50u);
}

TEST(ScipClientBitRate, RatesTheUartRefusesArePassedOverAndCounted) {
  ScipBench bench(urg(19200), urg_params());
  bench.uart.max_bit_rate_bps = 115200;  // a port that cannot run faster
  bench.sensor->dead_from_ms = 0;
  bench.sensor->dead_until_ms = 1u << 30;
  ASSERT_TRUE(bench.run_until([&] { return bench.counters().bit_rate_sweeps >= 1; }, 3000));
  EXPECT_EQ(bench.uart.rates_set, (Rates{115200, 19200, 38400, 57600, 115200}));
  EXPECT_EQ(bench.counters().bit_rate_refusals, 3u);  // 250000, 500000, 750000
  EXPECT_EQ(bench.counters().bit_rate_probes, 3u);
}

// scip2.md SS statuses other than 00: the sensor stays where it was heard, and so does the
// session (at 19200: slower, but streaming), counted.
struct Refusal {
  const char* status;
};
class ScipClientSsRefusal : public ::testing::TestWithParam<Refusal> {};

TEST_P(ScipClientSsRefusal, SessionRunsAtTheRateFound) {
  ScipBench bench(urg(19200), urg_params());
  bench.sensor->ss_status = GetParam().status;
  ASSERT_TRUE(bench.run_until_scans(2, 5000));
  EXPECT_EQ(tail(clean_commands_after(*bench.sensor, 0), 3), (Lines{"SS115200", "PP", kUrgMd}));
  EXPECT_EQ(bench.client->uart_bit_rate_bps(), 19200u);
  EXPECT_EQ(bench.sensor->bit_rate_bps(), 19200u);
  EXPECT_EQ(bench.counters().bit_rate_refusals, 1u);
  EXPECT_EQ(bench.counters().bit_rate_changes, 0u);
  EXPECT_EQ(bench.client->last_fault(), ScipFault::kBitRateRefused);
  EXPECT_EQ(bench.counters().reconnects, 0u);
}
INSTANTIATE_TEST_SUITE_P(Statuses, ScipClientSsRefusal,
                         ::testing::Values(Refusal{"01"}, Refusal{"02"}, Refusal{"03"},
                                           Refusal{"04"}));

// 02 for real: a sensor whose SS list lacks the configured rate.
TEST(ScipClientBitRate, RateTheSensorDoesNotOfferIsRefusedWith02) {
  ScriptedSensor::Options opt = urg(19200);
  opt.ss_rates = {19200, 57600};
  ScipBench bench(opt, urg_params());
  ASSERT_TRUE(bench.run_until_scans(2, 5000));
  EXPECT_EQ(bench.client->uart_bit_rate_bps(), 19200u);
  EXPECT_EQ(bench.counters().bit_rate_refusals, 1u);
}

TEST(ScipClientBitRate, UsbModelNeverTouchesTheRate) {
  ScipBench bench;  // UTM-30LX
  ASSERT_TRUE(bench.run_until_scans(2, 3000));
  EXPECT_TRUE(bench.uart.rates_set.empty());
  EXPECT_EQ(bench.client->uart_bit_rate_bps(), 0u);
  EXPECT_EQ(bench.counters().bit_rate_found_bps, 0u);
}

TEST(ScipClientBitRate, EmptyRateListKeepsTheConfiguredRateOnly) {
  drivers::ScipClientParams p = urg_params();
  p.search_bit_rate_count = 0;
  ScipBench bench(urg(19200), p);
  ASSERT_TRUE(bench.run_until([&] { return bench.counters().reconnects >= 2; }, 3000));
  EXPECT_EQ(bench.uart.rates_set, (Rates{115200}));
  EXPECT_EQ(bench.counters().bit_rate_probes, 0u);
  EXPECT_TRUE(bench.scans.empty());
}

}  // namespace
}  // namespace icam::test
