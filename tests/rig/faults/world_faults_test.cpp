// The fault plan's world faults and the laser faults the Hokuyo twin counts itself: a door
// moves a wall of the world and both the ray caster and the ODE walls see it (the laser looks
// through the opening, a door swung into the vehicle is a crash); a gust pushes the vehicle;
// stuck ranges, repeated stamps, stamp jumps and a SCIP 1.1 reboot are counted as the
// twin sends them. Bad entries are refused with the entry's line.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "rig/devices/hokuyo/analytic_room.h"
#include "rig/faults/fault_plan.h"
#include "rig/physics/ar100b_sim.h"
#include "rig/scenario/scenario_error.h"
#include "rig/world/ray_caster.h"

namespace rig::faults {
namespace {

using scenario::FaultEntry;
using Params = std::map<std::string, scenario::FaultParam>;

constexpr double kStepS = 0.001;  // the mission's physics step
constexpr double kRangeM = 30.0;  // UTM-30LX

FaultEntry entry(double t_s, std::string target, std::string kind, Params params = {},
                 std::optional<double> duration_s = std::nullopt) {
  FaultEntry e;
  e.t_s = t_s;
  e.target = std::move(target);
  e.kind = std::move(kind);
  e.params = std::move(params);
  e.duration_s = duration_s;
  e.source = {"d.yaml", 23, "faults[1]"};
  return e;
}

// A 10 m x 6 m room whose east wall has a 2 m door from (10, 2) to (10, 4).
world::World room_with_door() {
  world::World w;
  const auto plain = world::Material::plain;
  w.walls = {{{0, 0}, {10, 0}, 2.5, plain, "south"},    {{10, 0}, {10, 2}, 2.5, plain, "east_low"},
             {{10, 2}, {10, 4}, 2.5, plain, "door"},    {{10, 4}, {10, 6}, 2.5, plain, "east_high"},
             {{10, 6}, {0, 6}, 2.5, plain, "north"},    {{0, 6}, {0, 0}, 2.5, plain, "west"}};
  w.start = {5.0, 3.0, 0.0};
  w.start_altitude_m = 1.5;
  return w;
}

struct WorldBench {
  world::World world = room_with_door();
  world::RayCaster caster{world};
  physics::Ar100bParams params;
  physics::Ar100bSim sim{params, world, physics::DisturbanceParams::none(), 1};
  std::vector<std::string> events;
  FaultTargets targets() {
    FaultTargets t;
    t.world = &world;
    t.caster = &caster;
    t.physics = &sim;
    t.event = [this](double, const std::string& n, const nlohmann::json&) { events.push_back(n); };
    return t;
  }
  // Steps the plan and the physics together, as the mission does, hovering in place.
  void run(FaultPlan& plan, double until_s, double u_x = 0.0) {
    sim.set_sticks({u_x, 0.0, params.hover_stick(), 0.0});
    while (sim.time_s() + kStepS * 0.5 < until_s) {
      plan.step(sim.time_s() + kStepS);
      sim.step();
    }
  }
  // The beam due east from the room's centre (y = 3 crosses the door's middle).
  world::RayHit east() const { return caster.cast({5.0, 3.0}, 1.5, 0.0, kRangeM); }
};

std::string refusal(const FaultEntry& e, const world::World* w = nullptr) {
  try {
    validate_faults({e}, w);
  } catch (const scenario::ScenarioError& err) {
    return err.what();
  }
  return "accepted";
}

TEST(WorldFaults, SwingingDoorOpensForTheLaser) {
  WorldBench b;
  // Hinge at (10, 2), swung 90 deg clockwise: outwards, to lie along y = 2 from x = 10 to 12.
  FaultPlan plan({entry(1.0, "world", "door", {{"wall", std::string("door")}, {"swing_deg", -90.0}})}, 1, {},
                 b.targets());
  b.run(plan, 0.9);
  ASSERT_TRUE(b.east().hit);
  EXPECT_NEAR(b.east().range_m, 5.0, 1e-9);  // the closed door
  b.run(plan, 1.5);
  // Half open (45 deg, placed every 5 ms): the door's line x - y = 8 crosses y = 3 at x = 11.
  ASSERT_TRUE(b.east().hit);
  EXPECT_EQ(b.world.walls[b.east().wall_index].id, "door");
  EXPECT_NEAR(b.east().range_m, 6.0, 0.05);
  b.run(plan, 2.1);
  EXPECT_FALSE(b.east().hit);  // through the doorway, nothing within 30 m
  EXPECT_NEAR(b.world.walls[2].b_m.x(), 12.0, 1e-9);
  EXPECT_NEAR(b.world.walls[2].b_m.y(), 2.0, 1e-9);
  EXPECT_EQ(plan.records()[0].injected, 1u);
  EXPECT_EQ(b.events, (std::vector<std::string>{"fault_start", "door_open"}));
  EXPECT_DOUBLE_EQ(plan.summary()[0]["door_open_fraction"].get<double>(), 1.0);
  EXPECT_FALSE(b.sim.crashed());
}

TEST(WorldFaults, ADoorSwungIntoTheVehicleIsACrashOnTheDoor) {
  WorldBench b;
  // The vehicle hovers at (9, 3); the door swings inwards (counter-clockwise about (10, 2))
  // through where it is: at 45 deg the door's line passes through (9, 3).
  b.world.start = {9.0, 3.0, 0.0};
  physics::Ar100bSim sim(b.params, b.world, physics::DisturbanceParams::none(), 1);
  FaultTargets t = b.targets();
  t.physics = &sim;
  FaultPlan plan({entry(0.5, "world", "door", {{"wall", std::string("door")}, {"swing_deg", 90.0}, {"opening_s", 2.0}})},
                 1, {}, t);
  sim.set_sticks({0.0, 0.0, b.params.hover_stick(), 0.0});
  while (sim.time_s() < 3.0) {
    plan.step(sim.time_s() + kStepS);
    sim.step();
  }
  ASSERT_TRUE(sim.crashed());
  EXPECT_EQ(sim.crashes().front().wall_id, "door");
  // Contact starts once the door reaches the disc (radius 0.5): before it is half open.
  EXPECT_GT(sim.crashes().front().time_s, 0.5);
  EXPECT_LT(sim.crashes().front().time_s, 1.5);
}

TEST(WorldFaults, SlidingDoorOpensAndClosesAgain) {
  WorldBench b;
  // Slides 2 m along itself (north), in 0.5 s; closes again 3 s after it started.
  FaultPlan plan({entry(1.0, "world", "door", {{"wall", std::string("door")}, {"slide_m", 2.0}, {"opening_s", 0.5}}, 3.0)},
                 1, {}, b.targets());
  b.run(plan, 1.6);
  EXPECT_FALSE(b.east().hit);
  EXPECT_NEAR(b.world.walls[2].a_m.y(), 4.0, 1e-9);
  b.run(plan, 4.6);
  ASSERT_TRUE(b.east().hit);
  EXPECT_NEAR(b.east().range_m, 5.0, 1e-9);
  EXPECT_NEAR(b.world.walls[2].a_m.y(), 2.0, 1e-9);
  EXPECT_EQ(plan.records()[0].injected, 2u);  // opened, closed
  EXPECT_EQ(b.events, (std::vector<std::string>{"fault_start", "door_open", "fault_end", "door_closed"}));
}

TEST(WorldFaults, GustWindCarriesAHoveringVehicleAndIsCounted) {
  WorldBench b;
  FaultPlan plan({entry(1.0, "world", "gust", {{"wind_y_mps", -2.0}}, 2.0)}, 1, {}, b.targets());
  b.run(plan, 1.0);
  const double y0 = b.sim.state().position_m.y();
  EXPECT_NEAR(b.sim.state().velocity_mps.norm(), 0.0, 1e-6);
  b.run(plan, 3.0);
  // The drag acts on the velocity relative to the air: the vehicle drifts with the wind (-y),
  // slower than the wind itself.
  EXPECT_LT(b.sim.state().velocity_mps.y(), -0.3);
  EXPECT_GT(b.sim.state().velocity_mps.y(), -2.0);
  EXPECT_LT(b.sim.state().position_m.y(), y0 - 0.3);
  EXPECT_NEAR(b.sim.state().velocity_mps.x(), 0.0, 1e-6);
  EXPECT_EQ(plan.total_injected(), 1u);
}

TEST(WorldFaults, GustPushIsAnImpulse) {
  WorldBench b;
  FaultPlan plan({entry(0.5, "world", "gust", {{"accel_x_mps2", 1.0}}, 0.5)}, 1, {}, b.targets());
  b.run(plan, 1.0);
  // 1 m/s^2 for 0.5 s from rest, less what the drag took: just under 0.5 m/s.
  EXPECT_GT(b.sim.state().velocity_mps.x(), 0.4);
  EXPECT_LT(b.sim.state().velocity_mps.x(), 0.5);
}

TEST(WorldFaults, BadEntriesAreRefusedWithTheirLine) {
  const world::World w = room_with_door();
  auto has = [](const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos && message.find("d.yaml:23") != std::string::npos;
  };
  EXPECT_TRUE(has(refusal(entry(1, "world", "door", {{"wall", std::string("gate")}, {"swing_deg", 90.0}}), &w),
                  "no wall with id 'gate'"));
  EXPECT_TRUE(has(refusal(entry(1, "world", "door", {{"swing_deg", 90.0}})), "needs parameter 'wall'"));
  EXPECT_TRUE(has(refusal(entry(1, "world", "door", {{"wall", std::string("door")}, {"swing_deg", 90.0}, {"slide_m", 1.0}})),
                  "exactly one of 'swing_deg' and 'slide_m'"));
  EXPECT_TRUE(has(refusal(entry(1, "world", "door", {{"wall", std::string("door")}, {"slide_m", 1.0}, {"hinge", std::string("to")}})),
                  "only a swinging door has a hinge"));
  EXPECT_TRUE(has(refusal(entry(1, "world", "door", {{"wall", std::string("door")}, {"swing_deg", 90.0}, {"hinge", std::string("left")}})),
                  "must be from or to"));
  EXPECT_TRUE(has(refusal(entry(1, "world", "door", {{"wall", std::string("door")}, {"swing_deg", 0.0}})), "must not be 0"));
  EXPECT_TRUE(has(refusal(entry(1, "world", "door", {{"wall", std::string("door")}, {"swing_deg", 200.0}})), "params.swing_deg"));
  EXPECT_TRUE(has(refusal(entry(1, "world", "door", {{"wall", std::string("door")}, {"slide_m", 1.0}, {"opening_s", 2.0}}, 1.0)),
                  "must stay at least opening_s"));
  EXPECT_TRUE(has(refusal(entry(1, "world", "gust", {{"wind_x_mps", 3.0}})), "gust needs duration_s"));
  EXPECT_TRUE(has(refusal(entry(1, "world", "gust", {}, 1.0)), "gust needs a wind"));
  EXPECT_TRUE(has(refusal(entry(1, "world", "gust", {{"wind_x_mps", 8.0}, {"wind_y_mps", 8.0}}, 1.0)), "at most 10"));
  EXPECT_TRUE(has(refusal(entry(1, "world", "gust", {{"speed", 8.0}}, 1.0)), "unknown parameter"));
  EXPECT_TRUE(has(refusal(entry(1, "laser", "gust", {{"wind_x_mps", 1.0}}, 1.0)), "applies to world"));
  EXPECT_TRUE(has(refusal(entry(1, "world", "stall")), "applies to laser, vehicle or telemetry"));
  EXPECT_EQ(refusal(entry(1, "world", "door", {{"wall", std::string("door")}, {"swing_deg", -90.0}}), &w), "accepted");
  // The plan itself needs what the entry acts on.
  EXPECT_THROW(FaultPlan({entry(1, "world", "gust", {{"wind_x_mps", 1.0}}, 1.0)}, 1, {}, FaultTargets{}),
               scenario::ScenarioError);
  EXPECT_THROW(FaultPlan({entry(1, "world", "door", {{"wall", std::string("door")}, {"swing_deg", 9.0}})}, 1, {}, FaultTargets{}),
               scenario::ScenarioError);
}

// The Hokuyo twin streaming MD in a still room, stepped with the plan.
struct LaserBench {
  devices::hokuyo::HokuyoDevice dev{options(),
                                     devices::hokuyo::rectangular_room(devices::hokuyo::RoomOptions{}, [](double) {
                                       return devices::hokuyo::RoomPose{2.0, 1.5, 0.0};
                                     })};
  double t_s = 0.0;
  std::string out;
  static devices::hokuyo::HokuyoOptions options() {
    devices::hokuyo::HokuyoOptions o;
    o.start_in_scip11 = false;
    o.measurement.noise = false;
    return o;
  }
  void send(const std::string& s) {
    dev.receive(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(s.data()), s.size()), t_s);
  }
  void run(FaultPlan& plan, double until_s) {
    while (t_s + kStepS * 0.5 < until_s) {
      t_s += kStepS;
      plan.step(t_s);
      std::vector<uint8_t> bytes;
      dev.advance(t_s, bytes);
      out.append(bytes.begin(), bytes.end());
    }
  }
};

TEST(LaserFaults, StuckRangesRepeatedAndJumpingStampsCountWhatTheTwinSent) {
  LaserBench b;
  FaultTargets t;
  t.hokuyo = &b.dev;
  FaultPlan plan({entry(0.3, "laser", "stuck_ranges", {{"scans", 4.0}}), entry(0.6, "laser", "repeat_stamps", {{"scans", 3.0}}),
                  entry(0.9, "laser", "stamp_jump", {{"ms", 2000.0}}), entry(1.2, "laser", "stamp_jump", {{"ms", -500.0}})},
                 1, {}, t);
  b.send("MD0000108001000\n");
  b.run(plan, 1.6);
  const auto& r = plan.records();
  EXPECT_EQ(r[0].injected, 4u);
  EXPECT_EQ(r[1].injected, 3u);
  EXPECT_EQ(r[2].injected, 1u);  // one jump, however many scans carry the offset after it
  EXPECT_EQ(r[3].injected, 1u);  // the second jump is the second entry's, not the first's
  EXPECT_EQ(b.dev.faults().stamp_jumps_sent, 2u);
  EXPECT_EQ(plan.total_injected(), 9u);
}

TEST(LaserFaults, RebootInScip11CountsTheScip11Replies) {
  LaserBench b;
  FaultTargets t;
  t.hokuyo = &b.dev;
  FaultPlan plan({entry(0.2, "laser", "reboot", {{"scip11", 1.0}}, 0.3)}, 1, {}, t);
  b.run(plan, 0.6);
  EXPECT_TRUE(b.dev.scip11());
  b.run(plan, 2.0);  // powered again since 0.5 s
  b.send("QT\n");
  b.run(plan, 2.1);
  b.send("SCIP2.0\n");
  b.run(plan, 2.2);
  EXPECT_FALSE(b.dev.scip11());
  EXPECT_EQ(plan.records()[0].injected, 1u);
  EXPECT_EQ(plan.summary()[0]["scip11_replies"].get<uint64_t>(), 2u);
  EXPECT_NE(b.out.find("QT\nE\n\n"), std::string::npos);
}

}  // namespace
}  // namespace rig::faults
