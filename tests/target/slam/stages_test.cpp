// Steps 2-5 of the SLAM on hand-made inputs with known answers: preprocessing, clustering,
// split-and-merge, orthogonal fit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "target/slam/clustering.h"
#include "target/slam/orthogonal_fit.h"
#include "target/slam/preprocess.h"
#include "target/slam/split_merge.h"
#include "tests/target/slam/points_support.h"
#include "tests/target/slam/sim_world.h"

namespace icam::slam {
namespace {

constexpr double kDeg = 3.14159265358979 / 180.0;
using test::add_points;

// ---------------------------------------------------------------- 2. preprocessing
TEST(SlamPreprocess, DropsErrorCodesAndOutOfRangeAndRotatesByTheHeading) {
  // Beams at -90, 0, +90, +180 degrees (body frame).
  std::vector<uint16_t> ranges = {1000, 5, 2000, 31000, 1500};
  Scan scan;
  scan.range_mm = ranges.data();
  scan.count = static_cast<uint16_t>(ranges.size());
  scan.angle_first_rad = static_cast<float>(-90 * kDeg);
  scan.angle_step_rad = static_cast<float>(45 * kDeg);
  scan.range_min_mm = 20;
  scan.range_max_mm = 30000;
  SlamParams p;
  p.max_range_used_m = 30.0f;
  OwnedScanPoints<> pts;
  const float yaw = static_cast<float>(90 * kDeg);
  const PreprocessStats s = preprocess(scan, yaw, p, pts);
  EXPECT_EQ(s.valid_points, 3);
  EXPECT_EQ(s.dropped_points, 2);  // the error code 5 and 31000 beyond the maximum
  ASSERT_EQ(pts.size(), 3u);
  // Beam -90 deg at yaw 90 deg looks along world +x; beam 0 along world +y; beam +90 along -x.
  EXPECT_NEAR(pts[0].x_m, 1.0f, 1e-5);
  EXPECT_NEAR(pts[0].y_m, 0.0f, 1e-5);
  EXPECT_NEAR(pts[1].x_m, 0.0f, 1e-5);
  EXPECT_NEAR(pts[1].y_m, 2.0f, 1e-5);
  EXPECT_NEAR(pts[2].x_m, -1.5f, 1e-5);
  EXPECT_NEAR(pts[2].y_m, 0.0f, 1e-5);
}

TEST(SlamPreprocess, MaxRangeUsedDropsFarPoints) {
  std::vector<uint16_t> ranges = {1000, 15000, 2000};
  Scan scan;
  scan.range_mm = ranges.data();
  scan.count = 3;
  scan.angle_step_rad = 0.1f;
  scan.range_min_mm = 20;
  scan.range_max_mm = 30000;
  SlamParams p;
  p.max_range_used_m = 12.0f;
  OwnedScanPoints<> pts;
  const PreprocessStats s = preprocess(scan, 0.0f, p, pts);
  EXPECT_EQ(s.valid_points, 2);
  EXPECT_EQ(s.dropped_points, 1);
}

// ---------------------------------------------------------------- 3. clustering
TEST(SlamPreprocess, ScanLongerThanTheCallersBufferIsTruncatedAndReported) {
  // 12 values, a buffer of 8 (in a struct with a guard after it): 8 points, 4 dropped.
  std::vector<uint16_t> ranges(12, 2000);
  Scan scan;
  scan.range_mm = ranges.data();
  scan.count = static_cast<uint16_t>(ranges.size());
  scan.angle_step_rad = 0.01f;
  scan.range_min_mm = 20;
  scan.range_max_mm = 30000;
  struct Guarded {
    PointStorage<8> storage;
    Point2 after[4] = {{7.0f, 7.0f}, {7.0f, 7.0f}, {7.0f, 7.0f}, {7.0f, 7.0f}};
  } g;
  ScanPoints pts(g.storage.scratch());
  const PreprocessStats s = preprocess(scan, 0.0f, SlamParams{}, pts);
  EXPECT_TRUE(s.truncated);
  EXPECT_EQ(s.valid_points, 8);
  EXPECT_EQ(s.dropped_points, 4);
  EXPECT_EQ(pts.size(), 8u);
  for (const Point2& p : g.after) EXPECT_EQ(p.x_m, 7.0f);
  // Exactly the capacity: not truncated.
  scan.count = 8;
  EXPECT_FALSE(preprocess(scan, 0.0f, SlamParams{}, pts).truncated);
  // No buffer at all: every value dropped, reported.
  ScanPoints none;
  const PreprocessStats n = preprocess(scan, 0.0f, SlamParams{}, none);
  EXPECT_TRUE(n.truncated);
  EXPECT_EQ(n.valid_points, 0);
  EXPECT_EQ(n.dropped_points, 8);
}

TEST(SlamClustering, NewClusterWhereConsecutivePointsAreFartherThanQ) {
  OwnedScanPoints<> pts;
  add_points(pts, 0.0, 1.0, 1.0, 1.0, 11);   // 0.1 m spacing
  add_points(pts, 1.35, 1.0, 2.0, 1.0, 6);   // 0.35 m gap before: new cluster
  add_points(pts, 2.25, 1.0, 3.0, 1.0, 4);   // 0.25 m gap: same cluster as the previous
  add_points(pts, 5.0, 5.0, 5.1, 5.0, 2);    // isolated pair: too small, dropped
  add_points(pts, 6.0, 5.0, 7.0, 5.0, 6);
  SlamParams p;  // q = 0.3 m, clusters of at least 4 points
  Clusters c;
  const ClusterStats s = cluster_points(pts, p, c);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(s.small_dropped, 1);
  EXPECT_EQ(c[0].begin, 0);
  EXPECT_EQ(c[0].end, 11);
  EXPECT_EQ(c[1].begin, 11);
  EXPECT_EQ(c[1].end, 21);
  EXPECT_EQ(c[2].begin, 23);
  EXPECT_EQ(c[2].end, 29);
  EXPECT_FALSE(s.full);
}

TEST(SlamClustering, MoreClustersThanCapacityIsReported) {
  OwnedScanPoints<> pts;
  for (int k = 0; k < kMaxClusters + 10; ++k) add_points(pts, k * 1.0, 0.0, k * 1.0 + 0.1, 0.0, 5);
  Clusters c;
  const ClusterStats s = cluster_points(pts, SlamParams{}, c);
  EXPECT_TRUE(s.full);
  EXPECT_EQ(c.size(), kMaxClusters);
}

// ---------------------------------------------------------------- 4. split-and-merge
TEST(SlamSplitMerge, LShapeGivesTwoLinesMeetingAtTheCorner) {
  std::mt19937 rng(3);
  OwnedScanPoints<> pts;
  add_points(pts, 3.0, -1.0, 3.0, 2.0, 61, 0.01, &rng);   // wall x = 3
  add_points(pts, 2.95, 2.0, 0.0, 2.0, 60, 0.01, &rng);   // wall y = 2
  Clusters c;
  ASSERT_EQ(cluster_points(pts, SlamParams{}, c).clusters, 1);
  ScanLines lines;
  split_and_merge(pts, c, SlamParams{}, lines);
  ASSERT_EQ(lines.size(), 2u);
  // First line vertical through x = 3, second horizontal through y = 2.
  EXPECT_NEAR(std::fabs(lines[0].ux), 0.0, 0.02);
  EXPECT_NEAR(lines[0].cx_m, 3.0, 0.01);
  EXPECT_NEAR(std::fabs(lines[1].uy), 0.0, 0.02);
  EXPECT_NEAR(lines[1].cy_m, 2.0, 0.01);
  EXPECT_NEAR(lines[0].length_m(), 3.0, 0.05);
  EXPECT_NEAR(lines[1].length_m(), 3.0, 0.05);
  // The split point is the corner.
  const Point2 corner = lines[0].end();
  EXPECT_NEAR(corner.x_m, 3.0, 0.03);
  EXPECT_NEAR(corner.y_m, 2.0, 0.05);
}

TEST(SlamSplitMerge, NoisyStraightWallStaysOneLine) {
  // 30 mm noise makes single points stray beyond the 5 cm split threshold; the merge of
  // the fitted pieces must put the wall back together.
  std::mt19937 rng(4);
  OwnedScanPoints<> pts;
  add_points(pts, -3.0, 1.5, 4.0, 1.5, 200, 0.03, &rng);
  Clusters c;
  cluster_points(pts, SlamParams{}, c);
  ScanLines lines;
  const SplitMergeStats s = split_and_merge(pts, c, SlamParams{}, lines);
  ASSERT_EQ(lines.size(), 1u) << "splits " << s.splits << " merges " << s.merges;
  EXPECT_NEAR(lines[0].cy_m, 1.5, 0.01);
  EXPECT_EQ(lines[0].points.size(), 200);
}

TEST(SlamSplitMerge, StepInAWallIsNotMergedAway) {
  // A wall with a 0.2 m deep recess: five pieces, none merged across the step.
  OwnedScanPoints<> pts;
  add_points(pts, 0.0, 2.0, 2.0, 2.0, 41);
  add_points(pts, 2.0, 2.05, 2.0, 2.2, 4);
  add_points(pts, 2.05, 2.2, 3.0, 2.2, 20);
  add_points(pts, 3.0, 2.15, 3.0, 2.0, 4);
  add_points(pts, 3.05, 2.0, 5.0, 2.0, 40);
  Clusters c;
  cluster_points(pts, SlamParams{}, c);
  ScanLines lines;
  split_and_merge(pts, c, SlamParams{}, lines);
  int long_lines = 0;
  for (const FittedLine& l : lines) {
    if (l.length_m() > 0.5) {
      ++long_lines;
      const double y = l.cy_m;
      EXPECT_TRUE(std::fabs(y - 2.0) < 0.01 || std::fabs(y - 2.2) < 0.01) << y;
    }
  }
  EXPECT_EQ(long_lines, 3);
}

// ---------------------------------------------------------------- 5. orthogonal fit
ScanLines lines_of(const ScanPoints& pts) {
  Clusters c;
  cluster_points(pts, SlamParams{}, c);
  ScanLines lines;
  split_and_merge(pts, c, SlamParams{}, lines);
  return lines;
}

TEST(SlamOrthogonalFit, SnapsNearAxisLinesAndRejectsAThirtyDegreeWall) {
  std::mt19937 rng(6);
  OwnedScanPoints<> pts;
  // 2 deg off the x axis, mean y 1.0: snapped to an x line at y = mean.
  const double a = 2.0 * kDeg;
  add_points(pts, -2.0, 1.0 - 2.0 * std::tan(a), 2.0, 1.0 + 2.0 * std::tan(a), 80, 0.005, &rng);
  // A separate 30 degree wall.
  add_points(pts, 4.0, 0.0, 4.0 + 3.0 * std::cos(30 * kDeg), 3.0 * std::sin(30 * kDeg), 60, 0.005,
             &rng);
  // A separate wall near the y axis (1 deg), at x = -3.
  add_points(pts, -3.0, 3.0, -3.0 - 2.0 * std::tan(1.0 * kDeg), 5.0, 50, 0.005, &rng);
  const ScanLines lines = lines_of(pts);
  ASSERT_EQ(lines.size(), 3u);
  OrthoLines out;
  const OrthoFitStats s = orthogonal_fit(pts, lines, SlamParams{}, out);
  EXPECT_EQ(s.off_axis, 1);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].axis, Axis::kX);
  EXPECT_NEAR(out[0].offset_m, 1.0, 0.005);
  EXPECT_NEAR(out[0].from_m, -2.0, 0.01);
  EXPECT_NEAR(out[0].to_m, 2.0, 0.01);
  EXPECT_EQ(out[0].points, 80);
  EXPECT_EQ(out[1].axis, Axis::kY);
  EXPECT_NEAR(out[1].offset_m, -3.0 - std::tan(1.0 * kDeg), 0.005);
  EXPECT_NEAR(out[1].from_m, 3.0, 0.01);
  EXPECT_NEAR(out[1].to_m, 5.0, 0.01);
}

TEST(SlamOrthogonalFit, ToleranceFallsWithThePointCount) {
  const SlamParams p;
  EXPECT_EQ(orthogonal_tolerance_rad(p, static_cast<uint16_t>(p.tolerance_points[0] - 1)), 0.0f);
  float previous = 1.0f;
  for (uint16_t n = p.tolerance_points[0]; n < 400; ++n) {
    const float t = orthogonal_tolerance_rad(p, n);
    EXPECT_GT(t, 0.0f);
    EXPECT_LE(t, previous);
    previous = t;
  }
  // A 5 deg line: kept with 20 points, dropped with 100 (a long line that far off is slanted).
  std::mt19937 rng(7);
  for (int n : {20, 100}) {
    OwnedScanPoints<> pts;
    const double a = 5.0 * kDeg;
    const double len = n * 0.03;
    add_points(pts, 0.0, 1.0, len * std::cos(a), 1.0 + len * std::sin(a), n, 0.002, &rng);
    OrthoLines out;
    const OrthoFitStats s = orthogonal_fit(pts, lines_of(pts), p, out);
    EXPECT_EQ(out.size(), n == 20 ? 1u : 0u) << n;
    EXPECT_EQ(s.off_axis, n == 20 ? 0 : 1) << n;
  }
}

TEST(SlamOrthogonalFit, ShortOrSparseLinesAreDropped) {
  OwnedScanPoints<> pts;
  add_points(pts, 0.0, 1.0, 0.1, 1.0, 12);   // 0.1 m long: below line_min_length_m
  add_points(pts, 2.0, 1.0, 3.0, 1.0, 5);    // 5 points: below line_min_points
  OrthoLines out;
  const OrthoFitStats s = orthogonal_fit(pts, lines_of(pts), SlamParams{}, out);
  EXPECT_EQ(out.size(), 0u);
  EXPECT_EQ(s.too_small, 2);
}

}  // namespace
}  // namespace icam::slam
