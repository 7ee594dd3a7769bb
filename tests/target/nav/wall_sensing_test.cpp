// Wall sensing on synthetic UTM-30LX scans of simple corridors (corridor_world.h).
#include "target/nav/wall_sensing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "tests/target/nav/corridor_world.h"

namespace icam::testing {
namespace {

using nav::WallReport;
using nav::WallSensor;

// A 4 m corridor along x from x = -20 to 40: left wall y = +1.75, right wall y = -2.25.
World corridor() {
  World w;
  w.walls.push_back({-20, 1.75, 40, 1.75});
  w.walls.push_back({-20, -2.25, 40, -2.25});
  return w;
}

WallReport sense(const World& w, double x, double y, double yaw, float rotate = 0.0f, double noise = 0.0) {
  static std::mt19937 rng(3);
  ScanModel sm;
  sm.noise_m = noise;
  const auto pts = scan(w, x, y, yaw, sm, &rng);
  WallSensor s;
  return s.sense(pts.data(), pts.size(), rotate);
}

TEST(WallSensing, StraightCorridor) {
  const auto r = sense(corridor(), 0, 0, 0);
  ASSERT_TRUE(r.left_valid);
  ASSERT_TRUE(r.right_valid);
  EXPECT_NEAR(r.left_m, 1.75, 0.01);
  EXPECT_NEAR(r.right_m, 2.25, 0.01);
  EXPECT_FALSE(r.front_valid) << "nothing ahead within 30 m";
  EXPECT_FALSE(r.opening_left);
}

TEST(WallSensing, WithRangeNoiseTheMedianStaysClose) {
  const auto r = sense(corridor(), 0, 0, 0, 0.0f, 0.03);
  ASSERT_TRUE(r.left_valid);
  EXPECT_NEAR(r.left_m, 1.75, 0.02);
  EXPECT_NEAR(r.right_m, 2.25, 0.02);
}

TEST(WallSensing, FrontWall) {
  World w = corridor();
  w.walls.push_back({3.0, -2.25, 3.0, 1.75});
  const auto r = sense(w, 0, 0, 0);
  ASSERT_TRUE(r.front_valid);
  EXPECT_NEAR(r.front_m, 3.0, 0.02);
}

TEST(WallSensing, StrayReturnsAheadDoNotStopTheVehicle) {
  World w = corridor();
  w.walls.push_back({3.0, -2.25, 3.0, 1.75});
  ScanModel sm;
  auto pts = scan(w, 0, 0, 0, sm);
  // Two stray points (dust, a mixed pixel) 0.8 m ahead; one non-finite point.
  pts.push_back({0.8f, 0.0f});
  pts.push_back({0.8f, 0.1f});
  pts.push_back({std::numeric_limits<float>::quiet_NaN(), 0.0f});
  WallSensor s;
  const auto r = s.sense(pts.data(), pts.size());
  EXPECT_NEAR(r.front_m, 3.0, 0.05);
  EXPECT_EQ(s.rejected_points(), 1u);
}

// The vehicle 20° off the corridor axis: uncorrected, the median abeam reads about
// d/cos(20°); rotated by the yaw error, the perpendicular distance comes back.
TEST(WallSensing, RotationIntoTheCorridorFrame) {
  const double yaw = 20.0 * M_PI / 180.0;
  const auto raw = sense(corridor(), 0, 0, yaw);
  const auto fixed = sense(corridor(), 0, 0, yaw, static_cast<float>(yaw));
  EXPECT_GT(std::fabs(raw.left_m - 1.75), 0.05);
  EXPECT_NEAR(fixed.left_m, 1.75, 0.01);
  EXPECT_NEAR(fixed.right_m, 2.25, 0.01);
}

// The left wall ends at x = 1.0 where a 4 m wide side corridor opens to the left.
World with_side_corridor(double width) {
  World w;
  w.walls.push_back({-20, 1.75, 1.0, 1.75});           // left wall up to the edge
  w.walls.push_back({1.0, 1.75, 1.0, 20});             // side corridor, near wall
  w.walls.push_back({1.0 + width, 1.75, 1.0 + width, 20});  // side corridor, far wall
  w.walls.push_back({1.0 + width, 1.75, 40, 1.75});    // left wall after the opening
  w.walls.push_back({-20, -2.25, 40, -2.25});
  return w;
}

TEST(WallSensing, OpeningOnTheLeft) {
  const auto r = sense(with_side_corridor(4.0), 0, 0, 0);
  ASSERT_TRUE(r.opening_left);
  EXPECT_NEAR(r.opening_start_m, 1.0, 0.1);
  EXPECT_GE(r.opening_length_m, 2.5);
  EXPECT_TRUE(r.left_valid) << "the wall still runs beside the vehicle";
}

// Just past the edge, the side corridor's near wall runs away at right angles through the left
// sector: the distance is still the corridor wall's, not dragged outwards by it.
TEST(WallSensing, AtAnEdgeTheWallRunningAwayDoesNotCount) {
  const auto pts = scan(with_side_corridor(4.0), 1.75, 0, 0);
  WallSensor s;
  const auto r = s.sense(pts.data(), pts.size());
  ASSERT_TRUE(r.left_valid);
  EXPECT_NEAR(r.left_m, 1.75, 0.02);
  // What a plain median over the sector gives here (the band opened up to everything).
  nav::WallSensingParams plain;
  plain.side_reference_quantile = 0.0f;
  plain.side_band_m = 100.0f;
  WallSensor p(plain);
  EXPECT_GT(p.sense(pts.data(), pts.size()).left_m, 1.9f);
}

TEST(WallSensing, NarrowOpeningIsNotOne) {
  const auto r = sense(with_side_corridor(1.2), 0, 0, 0);  // a door 1.2 m wide
  EXPECT_FALSE(r.opening_left);
}

TEST(WallSensing, AbeamOfTheOpeningThereIsNoLeftWall) {
  const auto r = sense(with_side_corridor(4.0), 3.0, 0, 0);
  EXPECT_FALSE(r.left_valid);
  EXPECT_TRUE(r.opening_left);
  EXPECT_NEAR(r.opening_start_m, -1.0, 0.1) << "edge behind the window: free from its start";
}

// A deep opening the laser sees nothing through (no far wall within 30 m) looks like a wall
// that returns no echo: not taken for an opening by default, taken when the table allows it.
TEST(WallSensing, OpeningWithoutAFarWallNeedsThePermissiveSetting) {
  World w;
  w.walls.push_back({-20, 1.75, 1.0, 1.75});
  w.walls.push_back({1.0, 1.75, 1.0, 60});
  w.walls.push_back({-20, -2.25, 40, -2.25});
  const auto pts = scan(w, 0, 0, 0);
  WallSensor strict;
  EXPECT_FALSE(strict.sense(pts.data(), pts.size()).opening_left);
  nav::WallSensingParams p;
  p.opening_min_seen_free = 0.0f;
  WallSensor permissive(p);
  const auto r = permissive.sense(pts.data(), pts.size());
  EXPECT_TRUE(r.opening_left);
  EXPECT_NEAR(r.opening_start_m, 1.0, 0.1);
}

// 3 m of the left wall return nothing (dark paint, glass at a grazing angle): no opening.
TEST(WallSensing, AWallPatchWithoutEchoIsNotAnOpening) {
  auto pts = scan(corridor(), 0, 0, 0);
  std::vector<nav::ScanPoint> kept;
  for (const auto& p : pts)
    if (!(p.y_m > 1.7f && p.y_m < 1.8f && p.x_m > 0.5f && p.x_m < 3.5f)) kept.push_back(p);
  ASSERT_LT(kept.size(), pts.size() - 50);
  WallSensor s;
  EXPECT_FALSE(s.sense(kept.data(), kept.size()).opening_left);
  nav::WallSensingParams p;
  p.opening_min_seen_free = 0.0f;
  WallSensor permissive(p);
  EXPECT_TRUE(permissive.sense(kept.data(), kept.size()).opening_left) << "what the check is there for";
}

// --- The receding slanted wall (the hall's 25° wall) against real openings ---------------
// A wall slanted away from the flight direction leaves the depth strip ahead smoothly, so a
// free stretch opens in front of the vehicle with rays from beyond the depth crossing it (the
// wall itself, farther on): without the edge test it reads as an opening. The lasers: the
// UTM-30LX (30 m) and the URG-04LX (5.6 m), each with its range noise.
struct Laser {
  const char* name;
  ScanModel model;
  double noise_m;
};
std::vector<Laser> lasers() {
  ScanModel utm;
  return {{"utm-30lx", utm, 0.015}, {"urg-04lx", urg04lx(), 0.02}};
}

// A wall at angle_deg to the flight direction, receding to the left, perpendicular_m from the
// vehicle at the origin, from 3 m behind to 12 m ahead; the right wall 2.5 m away.
World receding_wall(double angle_deg, double perpendicular_m) {
  const double a = angle_deg * M_PI / 180.0;
  const double y0 = perpendicular_m / std::cos(a);  // where it crosses abeam
  World w;
  w.walls.push_back({-3, y0 - 3 * std::tan(a), 12, y0 + 12 * std::tan(a)});
  w.walls.push_back({-3, -2.5, 12, -2.5});
  return w;
}

std::vector<nav::ScanPoint> noisy_scan(const World& w, const Laser& l, unsigned seed) {
  std::mt19937 rng(seed);
  ScanModel sm = l.model;
  sm.noise_m = l.noise_m;
  return scan(w, 0, 0, 0, sm, &rng);
}

TEST(WallSensing, ARecedingSlantedWallIsNotAnOpening) {
  nav::WallSensingParams off;
  off.opening_max_continuation = 1.0f;  // the edge test disabled: what main did before
  int phantoms_without_the_test = 0;
  for (const Laser& l : lasers()) {
    for (double angle : {25.0, 45.0}) {
      for (double d : {1.8, 2.0, 2.2}) {
        for (unsigned seed = 1; seed <= 5; ++seed) {
          const auto pts = noisy_scan(receding_wall(angle, d), l, seed);
          WallSensor s;
          const auto r = s.sense(pts.data(), pts.size());
          EXPECT_FALSE(r.opening_left) << l.name << " " << angle << "° at " << d << " m, seed " << seed
                                       << ": opening at " << r.opening_start_m;
          WallSensor plain(off);
          if (plain.sense(pts.data(), pts.size()).opening_left) {
            ++phantoms_without_the_test;
            EXPECT_GE(s.receding_walls(), 1u) << "the rejection is counted";
          }
        }
      }
    }
  }
  std::printf("[figures] receding walls 25°/45° at 1.8-2.2 m, 2 lasers, 5 seeds: %d of 60 scans read as an"
              " opening without the edge test, 0 with it\n",
              phantoms_without_the_test);
  // The cases are the ones that fired: 25° from 2.2 m and 45° from 1.8 m on (UTM) or 2.0 m on
  // (URG); the count is their number, seed for seed.
  EXPECT_GE(phantoms_without_the_test, 30);
}

// The same wall slanted a few degrees off the corridor frame (the vehicle's yaw error, which
// the SLAM board removes with rotate_rad) is still one wall.
TEST(WallSensing, ARecedingWallSeenWithAYawErrorIsNotAnOpening) {
  for (const Laser& l : lasers()) {
    const auto pts = noisy_scan(receding_wall(25.0, 2.2), l, 7);
    WallSensor s;
    for (float yaw_err : {-0.05f, 0.05f}) EXPECT_FALSE(s.sense(pts.data(), pts.size(), yaw_err).opening_left) << l.name;
  }
}

// A doorway 4 m wide in a straight wall with a room behind it: the wall's points stop at the
// jamb and the rays past it land in the room. Still an opening, its edge where it was, and the
// answer is the one without the edge test for every case. The URG-04LX sees through only from
// near the edge into a shallow room (beyond, the back wall is past 5.6 m and the stretch is not
// seen free; unchanged by the edge test), so its cases are those.
World doorway(double edge_x, double width, double room_depth) {
  World w;
  w.walls.push_back({-20, 1.75, edge_x, 1.75});
  w.walls.push_back({edge_x, 1.75, edge_x, 1.75 + room_depth});
  w.walls.push_back({edge_x, 1.75 + room_depth, edge_x + width, 1.75 + room_depth});
  w.walls.push_back({edge_x + width, 1.75 + room_depth, edge_x + width, 1.75});
  w.walls.push_back({edge_x + width, 1.75, 40, 1.75});
  w.walls.push_back({-20, -2.25, 40, -2.25});
  return w;
}

TEST(WallSensing, ADoorwayInAStraightWallIsStillAnOpening) {
  struct Case {
    size_t laser;
    double edge_m, room_m;
  };
  const std::vector<Case> cases = {{0, 0.5, 3.0}, {0, 1.0, 3.0}, {0, 0.5, 5.0}, {0, 1.0, 5.0},
                                   {1, 0.0, 2.5}, {1, 0.5, 2.5}, {1, 0.0, 3.0}, {1, 0.0, 3.5}};
  nav::WallSensingParams off;
  off.opening_max_continuation = 1.0f;
  for (const Case& c : cases) {
    const Laser l = lasers()[c.laser];
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const auto pts = noisy_scan(doorway(c.edge_m, 4.0, c.room_m), l, seed);
      WallSensor s;
      const auto r = s.sense(pts.data(), pts.size());
      WallSensor plain(off);
      const auto p = plain.sense(pts.data(), pts.size());
      EXPECT_TRUE(r.opening_left) << l.name << " edge " << c.edge_m << " room " << c.room_m << " seed " << seed;
      EXPECT_EQ(r.opening_left, p.opening_left);
      EXPECT_NEAR(r.opening_start_m, c.edge_m, 0.15) << l.name;
      EXPECT_EQ(s.receding_walls(), 0u) << l.name;
    }
  }
}

// The left wall turns away 90° (the corner of the block the exp1 ring goes round): its points
// stop at the corner, the next rays land on the far walls of the crossing corridor. An opening,
// as before: the follower turns left there.
TEST(WallSensing, AnOpenCornerIsStillAnOpening) {
  for (double corner_x : {0.5, 1.0}) {
    World w;
    w.walls.push_back({-20, 1.75, corner_x, 1.75});
    w.walls.push_back({corner_x, 1.75, corner_x, 20});        // the block's side, edge-on
    w.walls.push_back({corner_x + 4, 5.75, corner_x + 4, 20});  // the crossing corridor's far wall
    w.walls.push_back({corner_x + 4, 5.75, 40, 5.75});
    w.walls.push_back({-20, -2.25, corner_x + 4, -2.25});
    const auto pts = noisy_scan(w, lasers()[0], 2);
    WallSensor s;
    const auto r = s.sense(pts.data(), pts.size());
    ASSERT_TRUE(r.opening_left) << corner_x;
    EXPECT_NEAR(r.opening_start_m, corner_x, 0.15);
    EXPECT_EQ(s.receding_walls(), 0u);
  }
}

// A doorway 3 m wide in the 25° wall, a room 3 m deep behind it, its edge 0.5 m ahead: the
// rays just past the edge land in the room, off the wall's line, so it can be told from the
// wall receding; the wall's resumed part beyond the door does not hide it.
TEST(WallSensing, ADoorwayInASlantedWallIsAnOpening) {
  const double a = 25.0 * M_PI / 180.0;
  const double y0 = 1.75;
  const double e = 0.5, width = 3.0, room = 3.0;
  const double ux = std::cos(a), uy = std::sin(a), nx = -uy, ny = ux;  // along the wall, into the room
  const double x0 = e, yd0 = y0 + e * std::tan(a), x1 = x0 + width * ux, yd1 = yd0 + width * uy;
  World w;
  w.walls.push_back({-3, y0 - 3 * std::tan(a), x0, yd0});
  w.walls.push_back({x1, yd1, 12, y0 + 12 * std::tan(a)});
  w.walls.push_back({x0, yd0, x0 + room * nx, yd0 + room * ny});
  w.walls.push_back({x1, yd1, x1 + room * nx, yd1 + room * ny});
  w.walls.push_back({x0 + room * nx, yd0 + room * ny, x1 + room * nx, yd1 + room * ny});
  w.walls.push_back({-3, -2.5, 12, -2.5});
  for (const Laser& l : lasers()) {
    const auto pts = noisy_scan(w, l, 4);
    WallSensor s;
    const auto r = s.sense(pts.data(), pts.size());
    ASSERT_TRUE(r.opening_left) << l.name;
    EXPECT_NEAR(r.opening_start_m, e, 0.2) << l.name;
  }
}

// More points in a sector than it keeps: thinned evenly, counted, and still right.
TEST(WallSensing, DenseSectorIsThinnedAndCounted) {
  std::vector<nav::ScanPoint> pts;
  for (int i = 0; i < 2000; ++i) pts.push_back({-1.0f + 2.0f * i / 1999.0f, 1.5f});
  WallSensor s;
  const auto r = s.sense(pts.data(), pts.size());
  EXPECT_TRUE(r.left_valid);
  EXPECT_NEAR(r.left_m, 1.5, 1e-6);
  EXPECT_EQ(s.thinned_sectors(), 1u);
}

TEST(WallSensing, TakesAFixedVectorToo) {
  const auto pts = scan(corridor(), 0, 0, 0);
  FixedVector<nav::ScanPoint, 1081> v;
  for (const auto& p : pts) ASSERT_TRUE(v.push_back(p));
  WallSensor s;
  const auto r = s.sense(v);
  EXPECT_NEAR(r.left_m, 1.75, 0.01);
}

TEST(WallSensing, NoPointsNoWalls) {
  WallSensor s;
  const auto r = s.sense(nullptr, 0);
  EXPECT_FALSE(r.left_valid || r.right_valid || r.front_valid);
  const auto r2 = s.sense(nullptr, 10);
  EXPECT_FALSE(r2.left_valid);
}

}  // namespace
}  // namespace icam::testing
