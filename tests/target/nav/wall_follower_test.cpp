// Left-wall following closed around the AR100B test model in simple corridors: distance kept,
// right turn at a blocking wall, left turn into an opening, loop end, override handover.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "tests/target/nav/mission_sim.h"

namespace icam::testing {
namespace {

using nav::MissionPhase;

std::string names(const std::vector<MissionPhase>& seq) {
  std::string s;
  for (auto p : seq) s += std::string(nav::phase_name(p)) + " ";
  return s;
}

// Deviation from the set wall distance over the follow periods (at least `after_s` into a
// follow leg) where a wall is truly beside the vehicle.
struct Keeping {
  double max_dev_m = 0;
  int samples = 0;
};
Keeping wall_keeping(const std::vector<PeriodRecord>& r, double target_m, double after_s = 0.0) {
  Keeping k;
  double leg_start = -1;
  for (const auto& p : r) {
    if (p.out.phase != MissionPhase::kFollow) {
      leg_start = -1;
      continue;
    }
    if (leg_start < 0) leg_start = p.t_s;
    if (p.t_s - leg_start < after_s || !(p.true_left_m < 3.0) || !p.walls.left_valid) continue;
    k.max_dev_m = std::max(k.max_dev_m, std::fabs(p.true_left_m - target_m));
    ++k.samples;
  }
  return k;
}

// A 4 m corridor along +x, closed 20 m ahead; the vehicle starts 1.5 m from the left wall,
// i.e. 0.25 m off the set distance, on the floor.
World dead_end() {
  World w;
  w.walls.push_back({-5, 1.5, 20, 1.5});
  w.walls.push_back({-5, -2.5, 20, -2.5});
  w.walls.push_back({20, -2.5, 20, 1.5});
  w.walls.push_back({-5, -2.5, -5, 1.5});
  return w;
}

TEST(WallFollowing, TakesOffKeepsTheDistanceAndTurnsRightAtTheEndWall) {
  MissionSim sim(dead_end(), 0, 0, 0);
  sim.run(120);
  const auto& r = sim.records();
  const auto seq = phase_sequence(r);
  ASSERT_GE(seq.size(), 3u) << names(seq);
  EXPECT_EQ(seq[0], MissionPhase::kTakeoff);
  EXPECT_EQ(seq[1], MissionPhase::kFollow);
  EXPECT_EQ(seq[2], MissionPhase::kTurnRightOnSpot) << names(seq);

  // The first turn: where it stopped and what yaw it settled at. (A 4 m wide dead end then
  // gives a second right turn at the corridor's right wall: a U-turn, as left-wall following
  // should.)
  size_t turn_start = 0, turn_end = 0;
  for (size_t i = 1; i < r.size() && turn_end == 0; ++i) {
    if (r[i].out.phase == MissionPhase::kTurnRightOnSpot && r[i - 1].out.phase == MissionPhase::kFollow)
      turn_start = i;
    if (r[i - 1].out.phase == MissionPhase::kTurnRightOnSpot && r[i].out.phase == MissionPhase::kFollow) turn_end = i;
  }
  ASSERT_GT(turn_end, 0u);
  const double stop_x = r[turn_start].truth.x_m;
  // Cruise on the first leg, once the takeoff transient is over: altitude and speed.
  double sum_speed = 0;
  int n = 0;
  double max_alt_dev = 0;
  for (size_t i = 0; i < turn_start; ++i) {
    const auto& p = r[i];
    if (p.out.phase != MissionPhase::kFollow || p.truth.x_m < 2.0) continue;
    sum_speed += p.truth.vx_mps;
    max_alt_dev = std::max(max_alt_dev, std::fabs(p.truth.z_m - 1.0));
    ++n;
  }
  ASSERT_GT(n, 20);
  const double mean_speed = sum_speed / n;
  const auto k = wall_keeping(std::vector<PeriodRecord>(r.begin(), r.begin() + turn_end), 1.75);
  std::printf("[figures] dead end: wall distance max deviation %.3f m over %d periods, mean speed %.3f m/s,"
              " altitude deviation %.3f m, stopped at x = %.2f (front wall 20), yaw after turn %.1f deg\n",
              k.max_dev_m, k.samples, mean_speed, max_alt_dev, stop_x, r[turn_end].truth.yaw_rad * 180 / M_PI);
  EXPECT_GT(k.samples, 50);
  EXPECT_LE(k.max_dev_m, 0.3);
  EXPECT_NEAR(mean_speed, 0.3, 0.05);
  EXPECT_LE(max_alt_dev, 0.1);
  EXPECT_NEAR(stop_x, 20 - 1.75, 0.3);
  EXPECT_NEAR(r[turn_end].truth.yaw_rad, -M_PI / 2, 3.5 * M_PI / 180);
  // Never closer than 0.8 m to a wall (the AR100B is 1 m across: 0.5 m is contact).
  for (const auto& p : r) {
    const double clearance = std::min({p.truth.y_m + 2.5, 1.5 - p.truth.y_m, 20 - p.truth.x_m, p.truth.x_m + 5});
    ASSERT_GT(clearance, 0.8) << "t " << p.t_s;
  }
}

// The hall (fixtures/scenarios/hall_urg04lx.yaml): no wall across the flight direction within reach,
// so the SLAM never measures x; the nav board dead-reckons it from the attitude. Before, the
// velocity loop took the standing x for a measurement and wound up (1.08 m/s into the end
// wall at 17.6 s); now it cruises at the set speed and stops at the end wall as usual.
TEST(WallFollowing, CruisesAndStopsAtTheEndWallWhenXIsNeverMeasured) {
  MissionSim sim(dead_end(), 0, 0, 0);
  sim.unmeasured_x = true;
  sim.run(120);
  const auto& r = sim.records();
  const auto seq = phase_sequence(r);
  ASSERT_GE(seq.size(), 3u) << names(seq);
  EXPECT_EQ(seq[2], MissionPhase::kTurnRightOnSpot) << names(seq);
  double max_speed = 0.0, min_cruise = 1e9;
  bool first_leg = true;  // until the first turn (then a U-turn flies back along −x)
  for (const auto& p : r) {
    if (p.out.phase == MissionPhase::kTurnRightOnSpot) first_leg = false;
    const double clearance = std::min({p.truth.y_m + 2.5, 1.5 - p.truth.y_m, 20 - p.truth.x_m, p.truth.x_m + 5});
    ASSERT_GT(clearance, 0.8) << "t " << p.t_s;
    max_speed = std::max(max_speed, std::hypot(p.truth.vx_mps, p.truth.vy_mps));
    if (first_leg && p.out.phase == MissionPhase::kFollow && p.truth.x_m > 3.0 && p.truth.x_m < 15.0)
      min_cruise = std::min(min_cruise, p.truth.vx_mps);
  }
  std::printf("[figures] x never measured: cruise >= %.2f m/s, top speed %.2f m/s\n", min_cruise, max_speed);
  EXPECT_LT(max_speed, 0.45);
  EXPECT_GT(min_cruise, 0.2);
}

TEST(WallFollowing, ReportsTurningWhileItTurnsOnTheSpot) {
  MissionSim sim(dead_end(), 0, 0, 0);
  sim.run(100);
  int turning_follow = 0, turning_turn = 0, turn_periods = 0;
  for (const auto& p : sim.records()) {
    if (p.out.phase == MissionPhase::kTurnRightOnSpot) {
      ++turn_periods;
      if (p.out.turning) ++turning_turn;
    }
    // While following straight with the yaw settled, the SLAM must map.
    if (p.out.phase == MissionPhase::kFollow && p.out.turning && p.t_s > 20 && p.truth.x_m < 15) ++turning_follow;
  }
  EXPECT_GT(turning_turn, 5);
  EXPECT_EQ(turning_follow, 0);
  // The rotation itself: turning reported whenever the yaw is more than 5° from the start.
  for (const auto& p : sim.records()) {
    if (p.out.phase != MissionPhase::kTurnRightOnSpot) continue;
    const double off = std::fabs(control::angle_diff(0.0f, static_cast<float>(p.truth.yaw_rad)));
    const double to_go = std::fabs(control::angle_diff(-control::kHalfPi, static_cast<float>(p.truth.yaw_rad)));
    if (off > 0.09 && to_go > 0.09) {
      EXPECT_TRUE(p.out.turning) << "t " << p.t_s;
    }
  }
  (void)turn_periods;
}

// A 4 m corridor along +x with a 4 m side corridor opening to the left at x = 10..14.
World side_corridor() {
  World w;
  w.walls.push_back({-5, 1.75, 10, 1.75});   // left wall up to the opening
  w.walls.push_back({10, 1.75, 10, 30});     // side corridor, near (west) wall
  w.walls.push_back({14, 1.75, 14, 30});     // side corridor, far (east) wall
  w.walls.push_back({14, 1.75, 30, 1.75});   // left wall after the opening
  w.walls.push_back({-5, -2.25, 30, -2.25}); // right wall
  w.walls.push_back({-5, -2.25, -5, 1.75});
  w.walls.push_back({30, -2.25, 30, 1.75});
  w.walls.push_back({10, 30, 14, 30});       // the side corridor's end
  return w;
}

TEST(WallFollowing, TurnsLeftIntoAnOpening) {
  MissionSim sim(side_corridor(), 0, 0, 0);
  sim.run(110);
  const auto& r = sim.records();
  const auto seq = phase_sequence(r);
  ASSERT_GE(seq.size(), 4u) << names(seq);
  EXPECT_EQ(seq[1], MissionPhase::kFollow);
  EXPECT_EQ(seq[2], MissionPhase::kTurnLeftIntoOpening) << names(seq);
  EXPECT_EQ(seq[3], MissionPhase::kFollow) << names(seq);
  // After the turn it flies north up the side corridor, the near wall (x = 10) on its left.
  double max_y = -10;
  double x_at_max_y = 0;
  for (const auto& p : r)
    if (p.truth.y_m > max_y) {
      max_y = p.truth.y_m;
      x_at_max_y = p.truth.x_m;
    }
  const auto k = wall_keeping(r, 1.75);
  std::printf("[figures] side corridor: up to y = %.1f m at x = %.2f (wall x = 10, set 11.75);"
              " wall distance max deviation %.3f m over %d periods; phases %s\n",
              max_y, x_at_max_y, k.max_dev_m, k.samples, names(seq).c_str());
  EXPECT_GT(max_y, 15.0);
  EXPECT_NEAR(x_at_max_y, 11.75, 0.3);
  EXPECT_LE(k.max_dev_m, 0.3);
}

// A 1.2 m door in the left wall is not an opening to turn into: the vehicle flies past it
// on its line and keeps the distance on both sides of it.
TEST(WallFollowing, FliesPastANarrowDoor) {
  World w;
  w.walls.push_back({-5, 1.75, 10, 1.75});
  w.walls.push_back({11.2, 1.75, 30, 1.75});
  w.walls.push_back({10, 1.75, 10, 6});    // the door's jambs and the room behind it
  w.walls.push_back({11.2, 1.75, 11.2, 6});
  w.walls.push_back({-5, -2.25, 30, -2.25});
  w.walls.push_back({-5, -2.25, -5, 1.75});
  w.walls.push_back({30, -2.25, 30, 1.75});
  MissionSim sim(w, 0, 0, 0);
  sim.run(90);
  const auto& r = sim.records();
  const auto seq = phase_sequence(r);
  double max_dev_near_door = 0;
  for (const auto& p : r)
    if (p.truth.x_m > 7 && p.truth.x_m < 15) max_dev_near_door = std::max(max_dev_near_door, std::fabs(p.truth.y_m));
  std::printf("[figures] narrow door: max distance error from 3 m before to 4 m after it %.3f m\n",
              max_dev_near_door);
  for (auto ph : seq) EXPECT_NE(ph, MissionPhase::kTurnLeftIntoOpening) << names(seq);
  EXPECT_GT(sim.model().state().x_m, 20.0);
  EXPECT_LE(max_dev_near_door, 0.1);
}

// The hall's 25° wall (fixtures/worlds/hall.yaml): after a corner the left wall runs away from
// the flight axis at 25°, seen with the URG-04LX (5.6 m) and its noise. The follower follows
// it (its line shifts out with the left distance) about 2.37 m across the axis, 2.15 m from
// the wall, as the hall's seed 7 flew at 2.0 m. The wall leaves the opening strip ahead
// smoothly, which without the edge test reads as an opening (the hall turned left into the 25°
// wall there: a 75 s hover once, a collision on seed 7); with it the follower keeps following
// until the end wall stops it.
World receding_25() {
  const double t = std::tan(25.0 * M_PI / 180.0);
  World w;
  w.walls.push_back({-5, 1.5, 0, 1.5});
  w.walls.push_back({0, 1.5, 16, 1.5 + 16 * t});
  w.walls.push_back({-5, -2.5, 16, -2.5});
  w.walls.push_back({16, -2.5, 16, 1.5 + 16 * t});
  w.walls.push_back({-5, -2.5, -5, 1.5});
  return w;
}

struct RecedingFlight {
  int left_turn_periods = 0;
  bool stopped_at_end_wall = false;
  double x_m = 0;  // where the flight ended
  uint32_t rejected = 0;
};
RecedingFlight fly_along_receding_wall(const nav::WallSensingParams& walls) {
  MissionSim sim(receding_25(), -3, -0.25, 0);
  sim.scan_model = urg04lx();
  sim.scan_model.noise_m = 0.02;
  sim.set_wall_sensing(walls);
  RecedingFlight f;
  while (sim.t_s() < 90) {
    sim.period();
    const auto& p = sim.records().back();
    f.x_m = p.truth.x_m;
    if (p.out.phase == MissionPhase::kTurnLeftIntoOpening) ++f.left_turn_periods;
    if (p.out.phase == MissionPhase::kTurnRightOnSpot) {
      f.stopped_at_end_wall = true;
      break;
    }
  }
  f.rejected = sim.wall_sensor().receding_walls();
  return f;
}

TEST(WallFollowing, FollowsARecedingWallWithoutTurningIntoIt) {
  const RecedingFlight with_test = fly_along_receding_wall({});
  nav::WallSensingParams off;
  off.opening_max_continuation = 1.0f;
  const RecedingFlight without_test = fly_along_receding_wall(off);
  std::printf("[figures] 25° receding wall, URG-04LX: without the edge test %d periods in a left turn (ended at"
              " x = %.1f m); with it %d, stopped at the end wall at x = %.1f m (%u scans rejected as a"
              " receding wall)\n",
              without_test.left_turn_periods, without_test.x_m, with_test.left_turn_periods, with_test.x_m,
              with_test.rejected);
  EXPECT_EQ(with_test.left_turn_periods, 0);
  EXPECT_TRUE(with_test.stopped_at_end_wall);
  EXPECT_GT(with_test.x_m, 12.0);
  EXPECT_GT(with_test.rejected, 0u);
  EXPECT_GT(without_test.left_turn_periods, 0) << "the geometry reproduces the phantom";
}

// The paper's second experiment (figure 10): a corridor with a corridor diverging to the left
// that ends in a room. Left-wall following must go up the side corridor, round the room and
// back down, and then continue along the main corridor.
//   main corridor y in [-2.25, 1.75], x in [-5, 40]; side corridor x in [10, 14] up to y = 8;
//   room x in [4, 20], y in [8, 16].
World corridor_with_room() {
  World w;
  w.walls.push_back({-5, 1.75, 10, 1.75});
  w.walls.push_back({14, 1.75, 40, 1.75});
  w.walls.push_back({-5, -2.25, 40, -2.25});
  w.walls.push_back({-5, -2.25, -5, 1.75});
  w.walls.push_back({40, -2.25, 40, 1.75});
  w.walls.push_back({10, 1.75, 10, 8});   // side corridor, west
  w.walls.push_back({14, 1.75, 14, 8});   // side corridor, east
  w.walls.push_back({4, 8, 10, 8});       // room, south (west part)
  w.walls.push_back({14, 8, 20, 8});      // room, south (east part)
  w.walls.push_back({4, 8, 4, 16});
  w.walls.push_back({4, 16, 20, 16});
  w.walls.push_back({20, 8, 20, 16});
  return w;
}

TEST(WallFollowing, IntoTheRoomAndBackToTheCorridor) {
  World w = corridor_with_room();
  MissionSim sim(w, 0, 0, 0);
  sim.run(400);
  const auto& r = sim.records();
  const auto seq = phase_sequence(r);
  double max_y = -10, min_x_in_room = 100;
  size_t back_in_corridor = 0;
  for (size_t i = 0; i < r.size(); ++i) {
    const auto& t = r[i].truth;
    max_y = std::max(max_y, t.y_m);
    if (t.y_m > 8) min_x_in_room = std::min(min_x_in_room, t.x_m);
    if (max_y > 12 && back_in_corridor == 0 && t.y_m < 0.5 && t.x_m > 20) back_in_corridor = i;
  }
  double min_clear = 1e9;
  for (const auto& p : r)
    for (int a = 0; a < 4; ++a) min_clear = std::min(min_clear, w.ray(p.truth.x_m, p.truth.y_m, a * M_PI / 2));
  const auto k = wall_keeping(r, 1.75);
  std::printf("[figures] corridor with room: up to y = %.1f, room's west side reached x = %.1f, back in the"
              " corridor at t = %.1f s; wall distance max deviation %.3f m; closest wall %.2f m\n  phases %s\n",
              max_y, min_x_in_room, back_in_corridor ? r[back_in_corridor].t_s : -1.0, k.max_dev_m, min_clear,
              names(seq).c_str());
  EXPECT_GT(max_y, 13.5) << "went round the room";
  EXPECT_LT(min_x_in_room, 6.5);
  ASSERT_GT(back_in_corridor, 0u) << "continued along the corridor";
  EXPECT_NEAR(r[back_in_corridor].truth.y_m, 0.0, 0.3) << "1.75 m from the corridor's left wall";
  EXPECT_LE(k.max_dev_m, 0.3);
  EXPECT_GT(min_clear, 1.0);
}

// A ring corridor 4 m wide around a 10 m × 6 m block. Started along the block's south side,
// heading east with the block on the left: four left turns round the block's corners, then
// back at the start.
World ring() {
  World w;
  w.add_box(0, 0, 10, 6);     // inner block
  w.add_box(-4, -4, 14, 10);  // outer walls
  return w;
}

TEST(WallFollowing, GoesRoundALoopAndEndsAtTheStart) {
  MissionSim sim(ring(), 5, -1.75, 0);
  sim.run(400);
  const auto& r = sim.records();
  const auto seq = phase_sequence(r);
  int left_turns = 0;
  for (auto p : seq) left_turns += p == MissionPhase::kTurnLeftIntoOpening;
  const auto& last = r.back();
  const auto k = wall_keeping(r, 1.75);
  std::printf("[figures] ring: %d left turns, done at t = %.1f s, %.2f m from the start, flown %.1f m;"
              " wall distance max deviation %.3f m over %d periods\n",
              left_turns, last.t_s, std::hypot(last.truth.x_m - 5, last.truth.y_m + 1.75),
              sim.follower().mission_end().distance_flown_m(), k.max_dev_m, k.samples);
  EXPECT_EQ(left_turns, 4) << names(seq);
  EXPECT_EQ(last.out.phase, MissionPhase::kDone) << names(seq);
  EXPECT_EQ(last.out.end_reason, nav::MissionEndReason::kLoopClosed);
  EXPECT_LT(std::hypot(last.truth.x_m - 5, last.truth.y_m + 1.75), 1.5);
  EXPECT_LE(k.max_dev_m, 0.3);
}

// The same ring the other way round (heading west, the outer wall on the left): the corners
// are blocking walls, four right turns.
TEST(WallFollowing, GoesRoundALoopTurningRight) {
  MissionSim sim(ring(), 5, -2.25, M_PI);
  sim.run(400);
  const auto& r = sim.records();
  const auto seq = phase_sequence(r);
  int right_turns = 0;
  for (auto p : seq) right_turns += p == MissionPhase::kTurnRightOnSpot;
  const auto k = wall_keeping(r, 1.75);
  std::printf("[figures] ring reversed: %d right turns, done at t = %.1f s; wall distance max deviation %.3f m\n",
              right_turns, r.back().t_s, k.max_dev_m);
  EXPECT_EQ(right_turns, 4) << names(seq);
  EXPECT_EQ(r.back().out.phase, MissionPhase::kDone) << names(seq);
  EXPECT_LE(k.max_dev_m, 0.3);
}

// The ring again with the boards' noise (SLAM pose ±2 cm, barometer ±3 cm, heading ±0.6°,
// laser range ±1 cm) and air flow: within 1 m of a wall the rotor wash pushes the vehicle
// towards it with up to 0.3 N (the paper: "closer to the wall ... disturbances").
TEST(WallFollowing, LoopWithNoiseAndAirFlowNearWalls) {
  Ar100bTestModelParams mp;
  mp.xy_noise_m = 0.02;
  mp.z_noise_m = 0.03;
  mp.yaw_noise_rad = 0.01;
  World w = ring();
  MissionSim sim(w, 5, -1.75, 0, {}, mp);
  sim.scan_model.noise_m = 0.01;
  sim.disturb = [w](Ar100bTestModel& m) {
    auto& s = m.state();
    m.disturbance_x_n = 0;
    m.disturbance_y_n = 0;
    for (int k = 0; k < 4; ++k) {
      const double a = k * M_PI / 2;
      const double d = w.ray(s.x_m, s.y_m, a);
      if (d < 2.0) {
        const double f = 0.3 * (2.0 - d) / 2.0;
        m.disturbance_x_n += f * std::cos(a);
        m.disturbance_y_n += f * std::sin(a);
      }
    }
  };
  sim.run(400);
  const auto& r = sim.records();
  const auto seq = phase_sequence(r);
  const auto k = wall_keeping(r, 1.75);
  double min_clear = 1e9;
  for (const auto& p : r)
    for (int a = 0; a < 4; ++a) min_clear = std::min(min_clear, w.ray(p.truth.x_m, p.truth.y_m, a * M_PI / 2));
  std::printf("[figures] noisy ring with air flow: done at t = %.1f s; wall distance max deviation %.3f m"
              " over %d periods; closest wall %.2f m\n", r.back().t_s, k.max_dev_m, k.samples, min_clear);
  EXPECT_EQ(r.back().out.phase, MissionPhase::kDone) << names(seq);
  EXPECT_LE(k.max_dev_m, 0.3);
  EXPECT_GT(min_clear, 1.0);
}

// The SLAM pauses during turns on the spot, so its pose does not move then: the x/y loops
// fly on their integrals alone (with the air flow pushing) and must still find the way on.
TEST(WallFollowing, LoopWithThePoseFrozenWhileTurning) {
  World w = ring();
  MissionSim sim(w, 5, -1.75, 0);
  sim.freeze_pose_while_turning = true;
  sim.disturb = [](Ar100bTestModel& m) { m.disturbance_x_n = 0.1; };  // a steady draught
  sim.run(400);
  const auto& r = sim.records();
  const auto seq = phase_sequence(r);
  const auto k = wall_keeping(r, 1.75);
  double min_clear = 1e9;
  for (const auto& p : r)
    for (int a = 0; a < 4; ++a) min_clear = std::min(min_clear, w.ray(p.truth.x_m, p.truth.y_m, a * M_PI / 2));
  std::printf("[figures] ring, pose frozen while turning, 0.1 N draught: done at t = %.1f s;"
              " wall distance max deviation %.3f m; closest wall %.2f m\n",
              r.back().t_s, k.max_dev_m, min_clear);
  EXPECT_EQ(r.back().out.phase, MissionPhase::kDone) << names(seq);
  EXPECT_LE(k.max_dev_m, 0.3);
  EXPECT_GT(min_clear, 1.0);
  int frozen = 0;
  for (const auto& p : r) frozen += p.out.turning;
  EXPECT_GT(frozen, 4 * 10) << "four turns of ~3 s each flown blind";
}

TEST(WallFollowing, TimeGoalEndsTheMission) {
  nav::WallFollowerParams p;
  p.end.time_limit_s = 30.0f;
  MissionSim sim(ring(), 5, -1.75, 0, p);
  sim.run(100);
  EXPECT_EQ(sim.records().back().out.phase, MissionPhase::kDone);
  EXPECT_EQ(sim.records().back().out.end_reason, nav::MissionEndReason::kTimeLimit);
  EXPECT_LT(sim.records().back().t_s, 45.0);
}

// The pilot takes over mid-corridor for 6 s, nudges the vehicle to the right and rotates it
// by ~25°, then gives it back with the sticks centred.
TEST(WallFollowing, PilotOverrideAndBumplessHandback) {
  MissionSim sim(dead_end(), 0, 0, 0);
  sim.pilot = [](double t) -> std::optional<control::Sticks> {
    if (t < 20.0 || t >= 26.0) return std::nullopt;
    if (t < 21.0) return control::Sticks{0.0f, -0.1f, 0.15f, 0.3f};
    if (t < 22.0) return control::Sticks{0.0f, 0.1f, 0.15f, 0.3f};
    return control::Sticks{0.0f, 0.0f, 0.15f, 0.0f};
  };
  sim.run(70);
  const auto& r = sim.records();
  bool saw_manual = false, saw_handover = false;
  size_t back = 0;
  for (size_t i = 0; i < r.size(); ++i) {
    if (r[i].t_s >= 20.0 && r[i].t_s < 26.0) {
      EXPECT_FALSE(r[i].out.commanding) << r[i].t_s;
      EXPECT_EQ(r[i].out.phase, MissionPhase::kHold);
      saw_manual = true;
    }
    if (r[i].out.handover) {
      saw_handover = true;
      back = i;
    }
  }
  ASSERT_TRUE(saw_manual);
  ASSERT_TRUE(saw_handover);
  // The first autonomous sticks equal the pilot's last; no jump in the following second.
  const control::Sticks pilot_last{0.0f, 0.0f, 0.15f, 0.0f};
  EXPECT_NEAR(r[back].sticks.u_x, pilot_last.u_x, 1e-4);
  EXPECT_NEAR(r[back].sticks.u_y, pilot_last.u_y, 1e-4);
  EXPECT_NEAR(r[back].sticks.u_psi, pilot_last.u_psi, 1e-4);
  float max_jump = 0;
  for (size_t i = back + 1; i < back + 5; ++i)
    max_jump = std::max({max_jump, std::fabs(r[i].sticks.u_x - r[i - 1].sticks.u_x),
                         std::fabs(r[i].sticks.u_y - r[i - 1].sticks.u_y),
                         std::fabs(r[i].sticks.u_psi - r[i - 1].sticks.u_psi)});
  const double yaw_at_back = r[back].truth.yaw_rad * 180 / M_PI;
  const double y_at_back = r[back].truth.y_m;
  // It holds, then resumes following: at the set distance again later.
  const auto seq = phase_sequence(r);
  std::vector<PeriodRecord> later;
  for (const auto& p : r)
    if (p.t_s > 40) later.push_back(p);
  const auto keep = wall_keeping(later, 1.75);
  const double later_dev = keep.max_dev_m;
  EXPECT_GT(keep.samples, 30);
  std::printf("[figures] override: handed back at yaw %.1f deg, y %.2f m; max stick step after %.3f;"
              " wall distance max deviation from 14 s after handback %.3f m; phases %s\n",
              yaw_at_back, y_at_back, max_jump, later_dev, names(seq).c_str());
  EXPECT_LT(max_jump, 0.15f);
  EXPECT_GT(std::fabs(yaw_at_back), 10.0) << "the pilot really turned it";
  EXPECT_LE(later_dev, 0.3);
  for (const auto& p : r) {
    const double clearance = std::min({p.truth.y_m + 2.5, 1.5 - p.truth.y_m, 20 - p.truth.x_m, p.truth.x_m + 5});
    ASSERT_GT(clearance, 0.8) << "t " << p.t_s;
  }
}

}  // namespace
}  // namespace icam::testing
