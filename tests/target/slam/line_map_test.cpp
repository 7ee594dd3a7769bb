// Step 7 of the SLAM: the map update (merge or add), the optimisation (no double lines),
// the change journal, and a full map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "target/heading/heading_estimator.h"
#include "target/slam/line_map.h"
#include "target/slam/ortho_slam.h"
#include "tests/target/slam/sim_world.h"

namespace icam::slam {
namespace {

MapLine line(Axis axis, float offset, float from, float to, uint16_t points) {
  MapLine m;
  m.axis = axis;
  m.offset_m = offset;
  m.from_m = from;
  m.to_m = to;
  m.points = points;
  return m;
}

bool has(const icam::FixedVector<uint16_t, kMaxJournalIds>& list, uint16_t id) {
  return std::find(list.begin(), list.end(), id) != list.end();
}

TEST(SlamMap, ParallelLineWithinTheThresholdsMergesWithWeightedOffsetAndUnitedExtent) {
  const SlamParams p;
  LineMap map;
  map.begin_update();
  ASSERT_EQ(map.integrate(line(Axis::kX, 2.00f, 0.0f, 3.0f, 300), p), Integration::kAdded);
  map.begin_update();
  // 0.08 m off, 0.05 m gap: merges; the offset moves by 100 / 400 of the difference.
  EXPECT_EQ(map.integrate(line(Axis::kX, 2.08f, 3.05f, 4.0f, 100), p), Integration::kMerged);
  ASSERT_EQ(map.size(), 1);
  EXPECT_NEAR(map[0].offset_m, 2.02f, 1e-5);
  EXPECT_FLOAT_EQ(map[0].from_m, 0.0f);
  EXPECT_FLOAT_EQ(map[0].to_m, 4.0f);
  EXPECT_EQ(map[0].points, 400);
  EXPECT_TRUE(has(map.journal().updated, map[0].id));
  EXPECT_TRUE(map.journal().added.empty());
}

TEST(SlamMap, WallEndsSurviveMergesOnlyWhereTheWallReallyEnds) {
  const SlamParams p;
  LineMap map;
  map.begin_update();
  MapLine a = line(Axis::kX, 1.0f, 0.0f, 4.0f, 100);
  a.wall_ends = kToIsWallEnd;  // a corner at x = 4
  ASSERT_EQ(map.integrate(a, p), Integration::kAdded);
  // The same end seen again within end_merge_m, the far end not: the corner stays.
  MapLine b = line(Axis::kX, 1.02f, 2.0f, 4.05f, 50);
  ASSERT_EQ(map.integrate(b, p), Integration::kMerged);
  EXPECT_EQ(map[0].wall_ends, kToIsWallEnd);
  EXPECT_FLOAT_EQ(map[0].to_m, 4.05f);
  // A line starting where the map line starts, seen there as a real end: that end joins.
  MapLine c = line(Axis::kX, 1.0f, 0.05f, 1.0f, 20);
  c.wall_ends = kFromIsWallEnd;
  ASSERT_EQ(map.integrate(c, p), Integration::kMerged);
  EXPECT_EQ(map[0].wall_ends, kFromIsWallEnd | kToIsWallEnd);
  // With the extent unknown (the axis along it unmeasured) a line reaching past the corner
  // changes neither the extent nor the ends.
  MapLine d = line(Axis::kX, 1.0f, 3.0f, 6.0f, 20);
  ASSERT_EQ(map.integrate(d, p, false), Integration::kMerged);
  EXPECT_EQ(map[0].wall_ends, kFromIsWallEnd | kToIsWallEnd);
  EXPECT_FLOAT_EQ(map[0].to_m, 4.05f);
  // Measured, the wall is seen going on past x = 4: that was no corner after all.
  ASSERT_EQ(map.integrate(d, p, true), Integration::kMerged);
  EXPECT_EQ(map[0].wall_ends, kFromIsWallEnd);
  EXPECT_FLOAT_EQ(map[0].to_m, 6.0f);
}

TEST(SlamMap, LinesBeyondTheThresholdsOrOfTheOtherAxisAreAdded) {
  const SlamParams p;
  LineMap map;
  map.begin_update();
  ASSERT_EQ(map.integrate(line(Axis::kX, 2.0f, 0.0f, 3.0f, 300), p), Integration::kAdded);
  EXPECT_EQ(map.integrate(line(Axis::kX, 2.12f, 0.0f, 3.0f, 50), p), Integration::kAdded);  // 0.12 m off
  EXPECT_EQ(map.integrate(line(Axis::kX, 2.0f, 3.15f, 5.0f, 50), p), Integration::kAdded);  // 0.15 m gap
  EXPECT_EQ(map.integrate(line(Axis::kY, 2.0f, 0.0f, 3.0f, 50), p), Integration::kAdded);   // other axis
  EXPECT_EQ(map.size(), 4);
  EXPECT_EQ(map.journal().added.size(), 4u);
  // Ids are distinct.
  for (uint16_t i = 0; i < map.size(); ++i)
    for (uint16_t j = static_cast<uint16_t>(i + 1); j < map.size(); ++j) EXPECT_NE(map[i].id, map[j].id);
}

TEST(SlamMap, ALineBridgingTwoMapLinesMergesThemAndTheJournalSaysWhich) {
  const SlamParams p;
  LineMap map;
  map.begin_update();
  ASSERT_EQ(map.integrate(line(Axis::kY, 5.0f, 0.0f, 2.0f, 200), p), Integration::kAdded);
  ASSERT_EQ(map.integrate(line(Axis::kY, 5.05f, 2.5f, 4.0f, 100), p), Integration::kAdded);
  map.optimise(p);
  ASSERT_EQ(map.size(), 2);  // 0.5 m apart: two lines
  const uint16_t big = map[0].id, small = map[1].id;
  map.begin_update();
  // A scan sees the wall across the gap: it merges into the nearer line, which now
  // touches the other; the optimisation merges them, the bigger one survives.
  EXPECT_EQ(map.integrate(line(Axis::kY, 5.04f, 1.5f, 2.6f, 40), p), Integration::kMerged);
  EXPECT_EQ(map.optimise(p), 1);
  ASSERT_EQ(map.size(), 1);
  EXPECT_EQ(map[0].id, big);
  EXPECT_FLOAT_EQ(map[0].from_m, 0.0f);
  EXPECT_FLOAT_EQ(map[0].to_m, 4.0f);
  EXPECT_EQ(map[0].points, 340);
  EXPECT_TRUE(has(map.journal().updated, big));
  EXPECT_TRUE(has(map.journal().removed, small));
  EXPECT_FALSE(has(map.journal().updated, small));
  EXPECT_EQ(map.find(small), nullptr);
}

TEST(SlamMap, LineAddedAndMergedAwayInOneUpdateIsNotInTheJournal) {
  const SlamParams p;
  LineMap map;
  map.begin_update();
  ASSERT_EQ(map.integrate(line(Axis::kX, 1.0f, 0.0f, 1.0f, 100), p), Integration::kAdded);
  ASSERT_EQ(map.integrate(line(Axis::kX, 1.0f, 1.5f, 2.5f, 10), p), Integration::kAdded);
  map.optimise(p);
  const uint16_t first = map[0].id;
  map.begin_update();
  ASSERT_EQ(map.integrate(line(Axis::kX, 1.0f, 3.0f, 4.0f, 10), p), Integration::kAdded);
  const uint16_t fresh = map.journal().added[0];
  // Bridges 2.5 .. 3.0: merges into the second line, then everything joins the first.
  ASSERT_EQ(map.integrate(line(Axis::kX, 1.0f, 0.9f, 3.1f, 30), p), Integration::kMerged);
  map.optimise(p);
  ASSERT_EQ(map.size(), 1);
  EXPECT_EQ(map[0].id, first);
  EXPECT_FALSE(has(map.journal().added, fresh));
  EXPECT_FALSE(has(map.journal().removed, fresh));
  EXPECT_EQ(map.journal().removed.size(), 1u);  // the second line of the previous update
  EXPECT_TRUE(has(map.journal().updated, first));
}

TEST(SlamMap, FullMapRefusesNewLinesReportsItAndStaysIntact) {
  const SlamParams p;
  LineMap map;
  map.begin_update();
  // kMaxMapLines separate lines: 0.5 m apart on a grid of x lines.
  for (uint16_t i = 0; i < kMaxMapLines; ++i) {
    const float offset = 0.5f * static_cast<float>(i % 64);
    const float from = 3.0f * static_cast<float>(i / 64);
    ASSERT_EQ(map.integrate(line(Axis::kX, offset, from, from + 2.0f, 10), p), Integration::kAdded) << i;
  }
  EXPECT_EQ(map.optimise(p), 0);
  ASSERT_TRUE(map.full());
  MapLine snapshot[kMaxMapLines];
  std::copy(map.begin(), map.end(), snapshot);
  map.begin_update();
  EXPECT_EQ(map.integrate(line(Axis::kY, 100.0f, 0.0f, 1.0f, 10), p), Integration::kDroppedFull);
  EXPECT_EQ(map.integrate(line(Axis::kY, 101.0f, 0.0f, 1.0f, 10), p), Integration::kDroppedFull);
  EXPECT_EQ(map.dropped_full(), 2u);
  EXPECT_TRUE(map.journal().added.empty());
  // A line that merges still merges when full.
  EXPECT_EQ(map.integrate(line(Axis::kX, 0.02f, 0.5f, 2.05f, 10), p), Integration::kMerged);
  map.optimise(p);
  ASSERT_EQ(map.size(), kMaxMapLines);
  for (uint16_t i = 1; i < kMaxMapLines; ++i) {
    EXPECT_EQ(map[i].id, snapshot[i].id);
    EXPECT_EQ(map[i].offset_m, snapshot[i].offset_m);
    EXPECT_EQ(map[i].to_m, snapshot[i].to_m);
  }
  EXPECT_NEAR(map[0].offset_m, 0.01f, 1e-6);
  EXPECT_FLOAT_EQ(map[0].to_m, 2.05f);
}

TEST(SlamMap, InvalidLinesAreRefused) {
  LineMap map;
  map.begin_update();
  EXPECT_EQ(map.integrate(line(Axis::kX, 1.0f, 2.0f, 1.0f, 10), SlamParams{}),
            Integration::kDroppedInvalid);
  EXPECT_EQ(map.integrate(line(Axis::kX, NAN, 0.0f, 1.0f, 10), SlamParams{}),
            Integration::kDroppedInvalid);
  EXPECT_EQ(map.size(), 0);
}

TEST(SlamMap, IdsStayUniqueAcrossTheWrap) {
  const SlamParams p;
  LineMap map;
  map.begin_update();
  ASSERT_EQ(map.integrate(line(Axis::kX, 0.0f, 0.0f, 1.0f, 10), p), Integration::kAdded);
  ASSERT_EQ(map.integrate(line(Axis::kX, 10.0f, 0.0f, 1.0f, 60000), p), Integration::kAdded);
  const uint16_t keep = map[0].id, big = map[1].id;
  // 70000 times: a new line beyond the big one's end (a new id), then a line bridging the
  // gap, so the optimisation merges the new line away. The id counter wraps past both.
  float end = 1.0f;
  for (uint32_t k = 0; k < 70000; ++k) {
    map.begin_update();
    ASSERT_EQ(map.integrate(line(Axis::kX, 10.0f, end + 1.0f, end + 2.0f, 1), p), Integration::kAdded) << k;
    const uint16_t fresh = map.journal().added[0];
    ASSERT_NE(fresh, 0);
    ASSERT_NE(fresh, keep);
    ASSERT_NE(fresh, big);
    ASSERT_EQ(map.integrate(line(Axis::kX, 10.0f, end - 0.05f, end + 1.05f, 1), p), Integration::kMerged);
    ASSERT_EQ(map.optimise(p), 1);
    ASSERT_EQ(map.size(), 2);
    end += 2.0f;
  }
  EXPECT_NE(map.find(keep), nullptr);
  EXPECT_NE(map.find(big), nullptr);
}

TEST(SlamMap, OrthoSlamJournalListsTheChangesOfEachMapUpdate) {
  // Two scans of a room through OrthoSlam: the first update adds every line, a pose-only
  // step leaves the map alone, the second update only updates lines.
  std::vector<uint16_t> ranges(360);
  Scan scan;
  scan.range_mm = ranges.data();
  scan.count = 360;
  scan.angle_first_rad = -3.14159265f;
  scan.angle_step_rad = 2.0f * 3.14159265f / 360.0f;
  scan.range_min_mm = 20;
  scan.range_max_mm = 30000;
  // A 6 x 4 m room centred on the vehicle, computed exactly.
  for (int i = 0; i < 360; ++i) {
    const double a = scan.angle_first_rad + scan.angle_step_rad * i;
    const double c = std::cos(a), s = std::sin(a);
    const double tx = std::fabs(c) > 1e-9 ? 3.0 / std::fabs(c) : 1e9;
    const double ty = std::fabs(s) > 1e-9 ? 2.0 / std::fabs(s) : 1e9;
    ranges[static_cast<size_t>(i)] = static_cast<uint16_t>(std::lround(std::min(tx, ty) * 1000.0));
  }
  StandaloneOrthoSlam<> slam;
  slam.reset(Pose2{});
  StepResult r = slam.step(scan, 0.0f, 0, true);
  ASSERT_TRUE(r.map_updated);
  // Four walls (the back wall comes in two pieces, first and last beams, merged in the map).
  EXPECT_EQ(r.map_lines, 4);
  EXPECT_EQ(r.lines_orthogonal, r.lines_added + r.lines_merged);
  EXPECT_EQ(slam.map().journal().added.size(), 4u);
  EXPECT_TRUE(slam.map().journal().updated.empty());
  r = slam.step(scan, 0.0f, 200, false);
  EXPECT_FALSE(r.map_updated);
  EXPECT_EQ(slam.map().journal().added.size(), 4u);  // still the last update's journal
  r = slam.step(scan, 0.0f, 400, true);
  EXPECT_EQ(r.lines_added, 0);
  EXPECT_EQ(r.lines_merged, r.lines_orthogonal);
  EXPECT_TRUE(slam.map().journal().added.empty());
  EXPECT_EQ(slam.map().journal().updated.size(), 4u);
  EXPECT_TRUE(slam.map().journal().removed.empty());
  for (const MapLine& l : slam.map()) {
    EXPECT_NEAR(std::fabs(l.offset_m), l.axis == Axis::kX ? 2.0f : 3.0f, 0.002f);
  }
}

TEST(SlamMemory, SlamAndHeadingFitTheBoardWithRoomFor500Lines) {
  static_assert(kMaxMapLines >= 500);
  // The scan's points are the caller's (scan_points.h): the board's one shared buffer.
  const size_t bytes = sizeof(OrthoSlam) + sizeof(heading::HeadingEstimator);
  std::printf("RAM (host): OrthoSlam %zu B (LineMap %zu B), HeadingEstimator %zu B, together %zu B of 65536;"
              " a 768-point scan scratch %zu B\n",
              sizeof(OrthoSlam), sizeof(LineMap), sizeof(heading::HeadingEstimator), bytes,
              sizeof(heading::HeadingStorage<768>));
  // Leave room in the 64 KiB for the scan scratch, the drivers, the telemetry and stacks.
  EXPECT_LE(bytes, 32u * 1024u);
}

TEST(SlamMemory, SharedPointBufferGivesTheSameStepsAsAnOwnOne) {
  // The board's way: the points buffer is overwritten by other modules between two steps;
  // OrthoSlam keeps nothing in it from one step to the next.
  test::World w;
  w.add_box(-3.0, -2.0, 3.0, 2.0);
  std::mt19937 rng(7);
  PointStorage<768> shared;
  OrthoSlam a(shared.scratch());
  StandaloneOrthoSlam<> b;
  a.reset(Pose2{});
  b.reset(Pose2{});
  for (int k = 0; k < 10; ++k) {
    const double x = 0.05 * k;
    const uint32_t now_ms = static_cast<uint32_t>(200 * k);
    test::SimScan s;
    test::make_scan(w, x, 0.0, 0.0, test::ScanSpec::utm30lx(), rng, now_ms, s);
    const StepResult ra = a.step(s.scan, 0.0f, now_ms, k % 5 == 0);
    const StepResult rb = b.step(s.scan, 0.0f, now_ms, k % 5 == 0);
    EXPECT_EQ(ra.pose.x_m, rb.pose.x_m);  // bit for bit
    EXPECT_EQ(ra.pose.y_m, rb.pose.y_m);
    EXPECT_EQ(ra.valid_points, rb.valid_points);
    EXPECT_EQ(ra.lines_orthogonal, rb.lines_orthogonal);
    EXPECT_EQ(ra.map_lines, rb.map_lines);
    EXPECT_FALSE(ra.scratch_full);
    for (Point2& p : shared.points) p = Point2{99.0f, -99.0f};  // the next user
  }
  EXPECT_NEAR(a.pose().x_m, 0.45f, 0.01f);
  ASSERT_EQ(a.map().size(), b.map().size());
  for (uint16_t i = 0; i < a.map().size(); ++i) EXPECT_EQ(a.map()[i].offset_m, b.map()[i].offset_m);
}

}  // namespace
}  // namespace icam::slam
