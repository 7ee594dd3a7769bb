// Negative evidence against map lines (see_through.h): the SLAM board's first map at flight
// altitude drops what the laser saw only from the ground.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "target/slam/line_map.h"
#include "target/slam/see_through.h"

namespace icam::slam {
namespace {

MapLine x_line(float y_m, float from_m, float to_m) {
  MapLine m;
  m.axis = Axis::kX;
  m.offset_m = y_m;
  m.from_m = from_m;
  m.to_m = to_m;
  m.points = 50;
  return m;
}

// Rays from the vehicle at the origin at 1° steps over [from_deg, to_deg] (0° = +x, 90° =
// +y) to the first of the horizontal walls y = wall_y (x within [x0, x1]) they meet.
struct Wall {
  float y_m, x0_m, x1_m;
};
void cast(OwnedScanPoints<>& pts, const std::vector<Wall>& walls, int from_deg, int to_deg) {
  for (int d = from_deg; d <= to_deg; ++d) {
    const float a = static_cast<float>(d) * 3.14159265f / 180.0f;
    const float cx = std::cos(a), cy = std::sin(a);
    float best = INFINITY;
    for (const Wall& w : walls) {
      if (cy * w.y_m <= 0.0f) continue;
      const float t = w.y_m / cy;
      const float x = cx * t;
      if (x >= w.x0_m && x <= w.x1_m && t < best) best = t;
    }
    if (std::isfinite(best)) {
      ASSERT_TRUE(pts.push_back(Point2{cx * best, cy * best}));
    }
  }
}

TEST(SlamSeeThrough, AFaceTheRaysPassBeyondGoesAndTheWallBehindStays) {
  const SlamParams p;
  LineMap map;
  map.begin_update();
  // From the ground: a box face 9.5 m south (x 3.5..4.5) in front of the wall at 14.5 m.
  ASSERT_EQ(map.integrate(x_line(-9.5f, 3.5f, 4.5f), p), Integration::kAdded);
  ASSERT_EQ(map.integrate(x_line(-14.5f, -2.0f, 22.0f), p), Integration::kAdded);
  const uint16_t box_id = map[0].id;
  // At flight altitude the rays pass above the box and end on the wall.
  OwnedScanPoints<> pts;
  cast(pts, {{-14.5f, -2.0f, 22.0f}}, -135, -45);
  map.begin_update();
  EXPECT_EQ(remove_seen_through(map, pts, 0.0f, 0.0f, p), 1);
  ASSERT_EQ(map.size(), 1);
  EXPECT_FLOAT_EQ(map[0].offset_m, -14.5f);
  ASSERT_EQ(map.journal().removed.size(), 1u);
  EXPECT_EQ(map.journal().removed[0], box_id);
}

TEST(SlamSeeThrough, AFaceStillThereStays) {
  const SlamParams p;
  LineMap map;
  map.begin_update();
  ASSERT_EQ(map.integrate(x_line(-9.5f, 3.5f, 4.5f), p), Integration::kAdded);
  ASSERT_EQ(map.integrate(x_line(-14.5f, -2.0f, 22.0f), p), Integration::kAdded);
  // A wall as high as the flight: the rays end on its face, not beyond.
  OwnedScanPoints<> pts;
  cast(pts, {{-9.5f, 3.5f, 4.5f}, {-14.5f, -2.0f, 22.0f}}, -135, -45);
  map.begin_update();
  EXPECT_EQ(remove_seen_through(map, pts, 0.0f, 0.0f, p), 0);
  EXPECT_EQ(map.size(), 2);
}

TEST(SlamSeeThrough, ALineNoRayReachesStays) {
  const SlamParams p;
  LineMap map;
  map.begin_update();
  // North wall mapped from the ground; the scan now looks only south (field of view,
  // occlusion or reach): nothing says it is gone.
  ASSERT_EQ(map.integrate(x_line(4.0f, -2.0f, 6.0f), p), Integration::kAdded);
  OwnedScanPoints<> pts;
  cast(pts, {{-3.0f, -10.0f, 10.0f}}, -150, -30);
  map.begin_update();
  EXPECT_EQ(remove_seen_through(map, pts, 0.0f, 0.0f, p), 0);
  EXPECT_EQ(map.size(), 1);
}

TEST(SlamSeeThrough, FewerRaysThanTheMinimumOrMoreOnTheLineKeepIt) {
  SlamParams p;
  LineMap map;
  map.begin_update();
  ASSERT_EQ(map.integrate(x_line(-9.5f, 3.5f, 4.5f), p), Integration::kAdded);
  OwnedScanPoints<> pts;
  cast(pts, {{-14.5f, -2.0f, 22.0f}}, -135, -45);
  // About five rays cross the 1 m face at 9.5 m with 1° beams: ask for more.
  p.see_through_min_rays = 20;
  map.begin_update();
  EXPECT_EQ(remove_seen_through(map, pts, 0.0f, 0.0f, p), 0);
  // Half the face still there (x 4.0..4.5), half seen through: the rays ending on it win
  // only when they are as many or more.
  p.see_through_min_rays = 1;
  OwnedScanPoints<> half;
  cast(half, {{-9.5f, 4.0f, 4.5f}, {-14.5f, -2.0f, 22.0f}}, -135, -45);
  map.begin_update();
  EXPECT_EQ(remove_seen_through(map, half, 0.0f, 0.0f, p), 0);
}

}  // namespace
}  // namespace icam::slam
