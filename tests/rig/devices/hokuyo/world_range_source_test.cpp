// The world as the twin's RangeSource: beams from the sensor's pose at their own time, in
// the sensor's frame, against rig/world's walls; materials mapped; range limit kept; walls
// below the beam passed over.
#include "rig/devices/hokuyo/world_range_source.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

using namespace rig::devices::hokuyo;
namespace world = rig::world;

namespace {

constexpr double kPi = std::numbers::pi;

// A wall along x = x_m from y = -5 to 5.
world::Wall wall_at_x(double x_m, world::Material m, double height_m = 2.0) {
  world::Wall w;
  w.a_m = {x_m, -5.0};
  w.b_m = {x_m, 5.0};
  w.material = m;
  w.height_m = height_m;
  w.id = "x" + std::to_string(static_cast<int>(x_m));
  return w;
}

TEST(WorldRangeSource, CastsFromThePoseAtTheBeamsTimeInTheSensorFrame) {
  world::World w;
  w.walls = {wall_at_x(4.0, world::Material::plain), wall_at_x(-2.0, world::Material::dark)};
  const world::RayCaster caster(w);
  // The sensor moves along x at 1 m/s, facing +x; turned by pi it faces the dark wall.
  const RangeSource src = world_range_source(
      caster, [](double t_s) { return SensorPose{t_s, 0.0, 1.0, 0.0}; }, 30.0);
  RangeSample s = src(0.0, 0.0);
  EXPECT_TRUE(s.hit);
  EXPECT_NEAR(s.range_m, 4.0, 1e-9);
  EXPECT_EQ(s.surface, Surface::kPlain);
  EXPECT_NEAR(s.incidence_rad, 0.0, 1e-9);
  EXPECT_NEAR(src(1.5, 0.0).range_m, 2.5, 1e-9);  // later: nearer
  s = src(1.0, kPi);                               // behind the sensor
  EXPECT_NEAR(s.range_m, 3.0, 1e-9);
  EXPECT_EQ(s.surface, Surface::kDark);
  // 30 degrees to the left: 4 m / cos 30, at 30 degrees incidence.
  s = src(0.0, kPi / 6);
  EXPECT_NEAR(s.range_m, 4.0 / std::cos(kPi / 6), 1e-9);
  EXPECT_NEAR(s.incidence_rad, kPi / 6, 1e-9);
}

TEST(WorldRangeSource, KeepsTheRangeLimitAndPassesOverLowWalls) {
  world::World w;
  w.walls = {wall_at_x(1.0, world::Material::glass, 0.5), wall_at_x(6.0, world::Material::reflector)};
  const world::RayCaster caster(w);
  const RangeSource high = world_range_source(
      caster, [](double) { return SensorPose{0.0, 0.0, 1.0, 0.0}; }, 5.6);
  EXPECT_FALSE(high(0.0, 0.0).hit);  // over the low glass, and 6 m is beyond 5.6 m
  const RangeSource far = world_range_source(
      caster, [](double) { return SensorPose{0.0, 0.0, 1.0, 0.0}; }, 30.0);
  EXPECT_EQ(far(0.0, 0.0).surface, Surface::kReflector);
  const RangeSource low = world_range_source(
      caster, [](double) { return SensorPose{0.0, 0.0, 0.2, 0.0}; }, 30.0);
  const RangeSample s = low(0.0, 0.0);
  EXPECT_NEAR(s.range_m, 1.0, 1e-9);
  EXPECT_EQ(s.surface, Surface::kGlass);
}

TEST(WorldRangeSource, RefusesNoPoseAndANonPositiveRange) {
  world::World w;
  w.walls = {wall_at_x(4.0, world::Material::plain)};
  const world::RayCaster caster(w);
  EXPECT_THROW(world_range_source(caster, {}, 30.0), std::invalid_argument);
  EXPECT_THROW(world_range_source(caster, [](double) { return SensorPose{}; }, 0.0),
               std::invalid_argument);
}

TEST(WorldRangeSource, MapsEveryMaterial) {
  EXPECT_EQ(surface_of(world::Material::plain), Surface::kPlain);
  EXPECT_EQ(surface_of(world::Material::dark), Surface::kDark);
  EXPECT_EQ(surface_of(world::Material::glass), Surface::kGlass);
  EXPECT_EQ(surface_of(world::Material::reflector), Surface::kReflector);
}

}  // namespace
