// Far walls (clustering.h's adaptive breakpoint, orthogonal_fit.h's beam-width check): the end
// wall of a corridor 22 m away, faced head-on, becomes a line that measures the position
// along the corridor; a far wall seen obliquely, whose offset the beam width blurs, and
// far points with lost beams or a depth step between them do not join.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "target/slam/clustering.h"
#include "target/slam/orthogonal_fit.h"
#include "target/slam/preprocess.h"
#include "target/slam/split_merge.h"
#include "tests/target/slam/sim_world.h"

namespace icam::slam {
namespace {

using test::make_scan;
using test::ScanSpec;
using test::SimScan;
using test::World;

// The board's scan: 1 deg values over 270 deg (UTM-30LX with MD cluster 4).
struct Stages {
  OwnedScanPoints<> points;
  Clusters clusters;
  ScanLines lines;
  OrthoLines ortho;
  OrthoFitStats fit;
};

void run_stages(const World& w, double x, double y, const SlamParams& p, Stages& s) {
  ScanSpec spec;
  spec.count = 271;
  spec.step_rad = 3.14159265358979 / 180.0;
  spec.noise_sigma_m = 0.01;
  std::mt19937 rng(5);
  SimScan scan;
  make_scan(w, x, y, 0.0, spec, rng, 0, scan);
  preprocess(scan.scan, 0.0f, p, s.points);
  cluster_points(s.points, p, s.clusters, scan.scan.angle_step_rad);
  split_and_merge(s.points, s.clusters, p, s.lines);
  s.fit = orthogonal_fit(s.points, s.lines, p, s.ortho, scan.scan.range_max_mm / 1000.0f, scan.scan.angle_step_rad);
}

bool has_line(const OrthoLines& lines, Axis axis, float offset_m, float tolerance_m) {
  for (const OrthoLine& l : lines) {
    if (l.axis == axis && std::fabs(l.offset_m - offset_m) < tolerance_m) return true;
  }
  return false;
}

World corridor() {
  World w;
  w.add(-2.0, -2.0, 22.0, -2.0);
  w.add(-2.0, 2.0, 22.0, 2.0);
  w.add(22.0, -2.0, 22.0, 2.0);  // the far end, 22 m ahead
  return w;
}

TEST(SlamFarWalls, TheFarEndWallFacedHeadOnIsALine) {
  Stages s;
  run_stages(corridor(), 0.0, 0.0, SlamParams{}, s);
  EXPECT_TRUE(has_line(s.ortho, Axis::kY, 22.0f, 0.05f)) << "the end wall 22 m ahead";
  // Without the adaptive breakpoint its points (0.38 m apart) fall apart into single points.
  SlamParams fixed_q;
  fixed_q.breakpoint_incidence_rad = 0.0f;
  Stages f;
  run_stages(corridor(), 0.0, 0.0, fixed_q, f);
  EXPECT_FALSE(has_line(f.ortho, Axis::kY, 22.0f, 0.05f));
}

TEST(SlamFarWalls, AWallAtTheLasersWholeReachIsUsed) {
  // The office mission's end wall is 30 m from the start: once the vehicle has moved 0.5 m
  // it is 29.5 m ahead, inside the UTM-30LX's 30 m, and the default takes it (1 deg values
  // 0.51 m apart, about 8 across the 4 m corridor).
  World w;
  w.add(-2.0, -2.0, 29.5, -2.0);
  w.add(-2.0, 2.0, 29.5, 2.0);
  w.add(29.5, -2.0, 29.5, 2.0);
  Stages s;
  run_stages(w, 0.0, 0.0, SlamParams{}, s);
  EXPECT_TRUE(has_line(s.ortho, Axis::kY, 29.5f, 0.05f)) << "the end wall 29.5 m ahead";
  // Cut at 25 m (the earlier default), the wall is not seen at all.
  SlamParams cut;
  cut.max_range_used_m = 25.0f;
  Stages c;
  run_stages(w, 0.0, 0.0, cut, c);
  EXPECT_FALSE(has_line(c.ortho, Axis::kY, 29.5f, 0.5f));
}

TEST(SlamFarWalls, AFarObliqueWallIsDroppedTheSameWallNearIsKept) {
  // A 3 m wall at y = 5, x = 5 .. 8: from the origin it is 7 to 9.4 m away at 32 to 45 deg,
  // so a 1 deg value may sit 0.11 m across it: dropped. From (6.5, 2) it is 3 m away: kept.
  World w;
  w.add(5.0, 5.0, 8.0, 5.0);
  Stages far;
  run_stages(w, 0.0, 0.0, SlamParams{}, far);
  EXPECT_GT(far.fit.beam_limited, 0u);
  EXPECT_FALSE(has_line(far.ortho, Axis::kX, 5.0f, 0.2f));
  Stages near;
  run_stages(w, 6.5, 2.0, SlamParams{}, near);
  EXPECT_EQ(near.fit.beam_limited, 0u);
  EXPECT_TRUE(has_line(near.ortho, Axis::kX, 3.0f, 0.03f));
  // With the check off the far view keeps it, with its blurred offset.
  SlamParams no_check;
  no_check.max_beam_offset_error_m = 1.0f;
  Stages kept;
  run_stages(w, 0.0, 0.0, no_check, kept);
  EXPECT_TRUE(has_line(kept.ortho, Axis::kX, 5.0f, 0.2f));
}

TEST(SlamFarWalls, LostBeamsBetweenFarPointsDoNotJoinThem) {
  // Two points 20 m out, 5 deg apart (the beams between returned nothing): not neighbours,
  // so only cluster_gap_m joins them, and 1.7 m apart they stay apart.
  SlamParams p;
  const float step_rad = 3.14159265358979f / 180.0f;
  const Point2 a{20.0f, 0.0f};
  const Point2 b{20.0f * cosf(5.0f * step_rad), 20.0f * sinf(5.0f * step_rad)};
  EXPECT_FALSE(same_cluster(a, b, p, step_rad));
  // Neighbouring beams on the same far wall (0.35 m apart) do join.
  const Point2 c{20.0f * cosf(step_rad), 20.0f * sinf(step_rad)};
  EXPECT_TRUE(same_cluster(a, c, p, step_rad));
  // A depth step along one bearing (a point 1 m behind the next beam's wall) does not.
  const Point2 d{21.0f * cosf(step_rad), 21.0f * sinf(step_rad)};
  EXPECT_FALSE(same_cluster(a, d, p, step_rad));
}

}  // namespace
}  // namespace icam::slam
