// Step 5a of the SLAM: real wall ends (corners, edges against a farther background) told
// from where the view of a wall merely stops, and the position along a corridor measured by
// them (motion_estimate.h).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "target/slam/clustering.h"
#include "target/slam/orthogonal_fit.h"
#include "target/slam/ortho_slam.h"
#include "target/slam/preprocess.h"
#include "target/slam/split_merge.h"
#include "tests/target/slam/sim_world.h"

namespace icam::slam {
namespace {

using test::make_scan;
using test::ScanSpec;
using test::SimScan;
using test::World;

constexpr double kPi = 3.14159265358979;

// Stages 2-5 on one scan from (x, y), heading 0 (the UTM-30LX's 270 deg at 0.25 deg).
struct Extracted {
  OwnedScanPoints<> points;
  Clusters clusters;
  ScanLines lines;
  OrthoLines ortho;
};

void extract(const World& w, double x, double y, Extracted& e, const SlamParams& p = {}) {
  ScanSpec spec;
  spec.count = 1081;
  spec.step_rad = 0.25 * kPi / 180.0;
  spec.noise_sigma_m = 0.005;
  std::mt19937 rng(7);
  SimScan s;
  make_scan(w, x, y, 0.0, spec, rng, 0, s);
  preprocess(s.scan, 0.0f, p, e.points);
  cluster_points(e.points, p, e.clusters);
  split_and_merge(e.points, e.clusters, p, e.lines);
  orthogonal_fit(e.points, e.lines, p, e.ortho, s.scan.range_max_mm / 1000.0f);
}

// The scan line of this axis nearest to offset (vehicle-centred), or nullptr.
const OrthoLine* find_line(const OrthoLines& lines, Axis axis, float offset, float from_near) {
  const OrthoLine* best = nullptr;
  for (const OrthoLine& l : lines) {
    if (l.axis != axis || std::fabs(l.offset_m - offset) > 0.1f) continue;
    if (best == nullptr || std::fabs(l.from_m - from_near) < std::fabs(best->from_m - from_near)) best = &l;
  }
  return best;
}

TEST(SlamWallEnds, EdgeAgainstAFartherBackgroundIsAWallEnd) {
  // A corridor's north wall (y = 1.5) ends at x = 8 where a branch opens; the branch's far
  // wall (x = 12) shows behind the edge. Seen from (6, 0): the edge is 2.5 m away.
  World w;
  w.add(-2.0, 1.5, 8.0, 1.5);
  w.add(12.0, 1.5, 12.0, 7.5);
  w.add(-2.0, -2.5, 22.0, -2.5);
  Extracted e;
  extract(w, 6.0, 0.0, e);
  const OrthoLine* north = find_line(e.ortho, Axis::kX, 1.5f, -4.0f);
  ASSERT_NE(north, nullptr);
  EXPECT_NEAR(north->to_m, 2.0f, 0.03f);
  EXPECT_TRUE(north->wall_ends & kToIsWallEnd) << "the opening's edge";
  // Its west end is where the field of view stops (135 deg back), not a wall end.
  EXPECT_FALSE(north->wall_ends & kFromIsWallEnd);
  // The south wall runs out of the used range at both ends: no wall end at all.
  const OrthoLine* south = find_line(e.ortho, Axis::kX, -2.5f, -4.0f);
  ASSERT_NE(south, nullptr);
  EXPECT_EQ(south->wall_ends, 0);
  // From (2, 0) the same edge is 6 m ahead and seen at 14 deg: the beams land 11 cm apart
  // along the wall there, too coarse for an end (end_max_spacing_m).
  Extracted far;
  extract(w, 2.0, 0.0, far);
  const OrthoLine* oblique = find_line(far.ortho, Axis::kX, 1.5f, -4.0f);
  ASSERT_NE(oblique, nullptr);
  EXPECT_GT(oblique->to_m, 5.85f);
  EXPECT_FALSE(oblique->wall_ends & kToIsWallEnd);
}

TEST(SlamWallEnds, AnOccluderInFrontIsNotAWallEnd) {
  // A box in front of the wall hides part of it: the wall's pieces end at the box's shadow,
  // which is nearer, so neither piece has a wall end there.
  World w;
  w.add(-10.0, 3.0, 10.0, 3.0);
  w.add_box(0.8, 1.0, 1.2, 1.4);
  Extracted e;
  extract(w, 0.0, 0.0, e);
  int wall_pieces = 0;
  for (const OrthoLine& l : e.ortho) {
    if (l.axis != Axis::kX || std::fabs(l.offset_m - 3.0f) > 0.1f) continue;
    ++wall_pieces;
    // The shadow of the box on the wall spans about x = 1.7 .. 3.2.
    if (l.to_m > 0.0f && l.to_m < 3.0f) {
      EXPECT_FALSE(l.wall_ends & kToIsWallEnd) << "to " << l.to_m;
    }
    if (l.from_m > 1.0f && l.from_m < 4.0f) {
      EXPECT_FALSE(l.wall_ends & kFromIsWallEnd) << "from " << l.from_m;
    }
  }
  EXPECT_EQ(wall_pieces, 2);
}

TEST(SlamWallEnds, ACornerIsAWallEndOfBothWalls) {
  // Inside a room: every wall's two ends are corners.
  World w;
  w.add_box(-2.0, -2.0, 4.0, 2.5);
  Extracted e;
  extract(w, 0.0, 0.0, e);
  const OrthoLine* east = find_line(e.ortho, Axis::kY, 4.0f, -2.0f);
  const OrthoLine* north = find_line(e.ortho, Axis::kX, 2.5f, -2.0f);
  ASSERT_NE(east, nullptr);
  ASSERT_NE(north, nullptr);
  EXPECT_EQ(east->wall_ends, kFromIsWallEnd | kToIsWallEnd);
  // The north wall's west corner is 129 deg round from straight ahead: in view.
  EXPECT_TRUE(north->wall_ends & kToIsWallEnd);
  EXPECT_TRUE(north->wall_ends & kFromIsWallEnd);
}

TEST(SlamWallEnds, ASteppedWallEndsAtItsStep) {
  // The wall steps back by 1 m at x = 3 (a recess): seen from the side of the nearer part,
  // the step's outer edge shows the farther part behind it.
  World w;
  w.add(-6.0, 2.0, 3.0, 2.0);
  w.add(3.0, 2.0, 3.0, 3.0);
  w.add(3.0, 3.0, 9.0, 3.0);
  Extracted e;
  extract(w, 0.0, 0.0, e);
  const OrthoLine* near_part = find_line(e.ortho, Axis::kX, 2.0f, -6.0f);
  ASSERT_NE(near_part, nullptr);
  EXPECT_NEAR(near_part->to_m, 3.0f, 0.05f);
  EXPECT_TRUE(near_part->wall_ends & kToIsWallEnd);
}

// The paper's second experiment's main corridor (fixtures/worlds/exp2_branch_room.yaml): 4 m
// wide, the start 2 m from its closed west end (the end wall mostly behind the laser's
// 270 deg), a branch opening off the north wall at x = 8 .. 12. Flying east at 0.3 m/s, the
// position along the corridor is measured only by wall ends: the west corner at first, the
// branch opening's edges later; no wall across the corridor is in view in between.
World corridor_with_branch() {
  World w;
  w.add(-2.0, -2.5, 22.0, -2.5);
  w.add(22.0, -2.5, 22.0, 1.5);
  w.add(22.0, 1.5, 12.0, 1.5);
  w.add(12.0, 1.5, 12.0, 7.5);
  w.add(12.0, 7.5, 8.0, 7.5);
  w.add(8.0, 7.5, 8.0, 1.5);
  w.add(8.0, 1.5, -2.0, 1.5);
  w.add(-2.0, 1.5, -2.0, -2.5);
  return w;
}

double fly_corridor(const SlamParams& p, double start_x, double speed_mps, int scans, bool* x_measured_once) {
  const World w = corridor_with_branch();
  ScanSpec spec;
  spec.count = 1081;
  spec.step_rad = 0.25 * kPi / 180.0;
  spec.noise_sigma_m = 0.01;
  std::mt19937 rng(11);
  StandaloneOrthoSlam<> slam(p);
  slam.reset(Pose2{static_cast<float>(start_x), 0.0f, 0.0f});
  double x = start_x;
  *x_measured_once = false;
  for (int k = 0; k < scans; ++k) {
    // The vehicle accelerates to its speed over the first 2 s (as the wall follower does).
    const double t = k * 0.2;
    const double v = speed_mps * std::min(1.0, t / 2.0);
    x += v * 0.2;
    SimScan s;
    make_scan(w, x, 0.0, 0.0, spec, rng, static_cast<uint32_t>((k + 1) * 200), s);
    const StepResult r = slam.step(s.scan, 0.0f, static_cast<uint32_t>((k + 1) * 200), k % 5 == 0);
    if (r.x_constrained && r.end_candidates_x > 0) *x_measured_once = true;
  }
  return slam.pose().x_m - x;
}

TEST(SlamWallEnds, TheOpeningsEdgesMeasureThePositionAlongTheCorridor) {
  SlamParams p;
  p.end_weight_m = 0.6f;  // off by default (slam_params.h says why)
  // Points up to 12 m only: the corridor's far end wall (22 m, faced head-on) would measure
  // x all along, and this is about the stretches where nothing across is in view.
  p.max_range_used_m = 12.0f;
  bool measured = false;
  // 10 m along the corridor, past the branch: with wall ends the error stays small.
  const double err = fly_corridor(p, 0.0, 0.3, 170, &measured);
  EXPECT_TRUE(measured);
  EXPECT_LT(std::fabs(err), 0.05) << "x error with wall ends " << err;
  // Without them, and with short lines held to min_support_m even when unambiguous, x goes
  // unmeasured while the vehicle gets going (the end wall's sliver in view is below
  // min_support_m), and the distance lost then (about 0.3 m) stays in every line mapped
  // afterwards.
  SlamParams no_ends = p;
  no_ends.end_weight_m = 0.0f;
  no_ends.min_support_unambiguous_m = no_ends.min_support_m;
  const double err_without = fly_corridor(no_ends, 0.0, 0.3, 170, &measured);
  EXPECT_FALSE(measured);
  EXPECT_GT(std::fabs(err_without), 0.2) << "x error without wall ends " << err_without;
  // The default takes the sliver as a measurement while it is the only candidate (the
  // office mission's take-off, motion_estimate.h): most of that loss is not incurred.
  SlamParams sliver = p;
  sliver.end_weight_m = 0.0f;
  const double err_sliver = fly_corridor(sliver, 0.0, 0.3, 170, &measured);
  EXPECT_LT(std::fabs(err_sliver), 0.1) << "x error without wall ends, sliver measured " << err_sliver;
}

}  // namespace
}  // namespace icam::slam
