// Every shipped scenario loads, and the paper's two experiments are the buildings the
// brief describes (floor area, corridor width, start pose, criteria).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>

#include "rig/report/run_metrics.h"
#include "rig/scenario/scenario_loader.h"

namespace rig::scenario {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(ICAM_SOURCE_DIR) / "fixtures/scenarios";

std::vector<std::filesystem::path> shipped_scenarios() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(kScenarios)) {
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Shoelace area of the closed polyline whose walls have ids "<id>.0", "<id>.1", ...
double polygon_area(const rig::world::World& w, const std::string& id) {
  double twice = 0;
  for (const auto& wall : w.walls) {
    if (wall.id.rfind(id + ".", 0) != 0) continue;
    twice += wall.a_m.x() * wall.b_m.y() - wall.b_m.x() * wall.a_m.y();
  }
  return std::abs(twice) / 2;
}

std::set<std::string> report_metric_names() {
  std::set<std::string> names;
  for (const auto& m : rig::report::metric_table(rig::report::RunMetrics{})) names.insert(m.name);
  return names;
}

TEST(Fixtures, EveryShippedScenarioLoads) {
  const auto files = shipped_scenarios();
  ASSERT_GE(files.size(), 5u);
  const auto metrics = report_metric_names();
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    Scenario sc;
    ASSERT_NO_THROW(sc = load_scenario(f)) << f;
    EXPECT_EQ(sc.name, f.stem().string());  // the file is named after the scenario
    EXPECT_FALSE(sc.world.walls.empty());
    EXPECT_EQ(sc.world.walls.size(), sc.world_source.wall_sources.size());
    EXPECT_GT(sc.time_limit_s, 0);
    EXPECT_FALSE(sc.pass_criteria.empty());
    // Every criterion names a metric the report computes, so none fails for a typo.
    for (const auto& c : sc.pass_criteria) EXPECT_TRUE(metrics.count(c.metric)) << c.metric;
    // Walls stand above the flight altitude (the laser must see them); only the hall (with
    // either laser) has clutter below it, on purpose.
    for (const auto& w : sc.world.walls) {
      if (w.height_m <= sc.mission.altitude_m) {
        EXPECT_EQ(sc.world_source.name, "hall") << sc.name << ": " << w.id;
      }
    }
  }
}

TEST(Fixtures, Exp1IsA150SquareMetreRingOf4MetreCorridor) {
  const Scenario sc = load_scenario(kScenarios / "exp1.yaml");
  EXPECT_EQ(sc.world_source.name, "exp1_ring");
  EXPECT_EQ(sc.world_source.file, (kScenarios / "../worlds/exp1_ring.yaml").lexically_normal().string());
  const double floor = polygon_area(sc.world, "outer") - polygon_area(sc.world, "block");
  EXPECT_NEAR(floor, 150.0, 1e-9);
  // Start: the world origin, heading +x, outer wall (y = 1.5) on the left at the wall
  // distance, the block 4 m - 1.5 m away on the right.
  EXPECT_EQ(sc.world.start.x_m, 0.0);
  EXPECT_EQ(sc.world.start.y_m, 0.0);
  EXPECT_EQ(sc.world.start.yaw_rad, 0.0);
  double outer_top = NAN, block_top = NAN;
  for (const auto& w : sc.world.walls) {
    if (w.id == "outer.0") outer_top = w.a_m.y();
    if (w.id == "block.0") block_top = w.a_m.y();
    EXPECT_DOUBLE_EQ(w.height_m, 2.0);
  }
  EXPECT_DOUBLE_EQ(outer_top - sc.world.start.y_m, sc.mission.wall_distance_m);
  EXPECT_DOUBLE_EQ(outer_top - block_top, 4.0);
  EXPECT_EQ(sc.mission.end.kind, EndKind::kBackAtStart);
  EXPECT_GE(sc.mission.altitude_m, 1.0);
  EXPECT_LE(sc.mission.altitude_m, 1.5);
}

TEST(Fixtures, PaperExperimentsCarryThePapersCriteria) {
  const std::vector<std::tuple<std::string, CompareOp, double>> expected{
      {"map_mean_error_m", CompareOp::kLessEqual, 0.05},
      {"map_max_error_m", CompareOp::kLessEqual, 0.15},
      {"map_precision", CompareOp::kGreaterEqual, 0.95},
      {"wall_recall", CompareOp::kGreaterEqual, 0.90},
      {"double_lines", CompareOp::kLessEqual, 1},
      {"heading_rms_deg", CompareOp::kLessEqual, 1.0},
      {"heading_max_deg", CompareOp::kLessEqual, 3},
      {"final_position_error_m", CompareOp::kLessEqual, 0.15},
      {"collisions", CompareOp::kEqual, 0},
      {"mission_complete", CompareOp::kEqual, 1},
  };
  for (const char* name : {"exp1.yaml", "exp2.yaml"}) {
    const Scenario sc = load_scenario(kScenarios / name);
    ASSERT_EQ(sc.pass_criteria.size(), expected.size()) << name;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(sc.pass_criteria[i].metric, std::get<0>(expected[i])) << name;
      EXPECT_EQ(sc.pass_criteria[i].op, std::get<1>(expected[i])) << name;
      EXPECT_DOUBLE_EQ(sc.pass_criteria[i].limit, std::get<2>(expected[i])) << name;
    }
  }
}

TEST(Fixtures, Exp2HasABranchToTheLeftEndingInARoomAndClosedEnds) {
  const Scenario sc = load_scenario(kScenarios / "exp2.yaml");
  // One closed outline: 12 walls, no gap anywhere, so the mission has to end.
  ASSERT_EQ(sc.world.walls.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(sc.world.walls[i].b_m, sc.world.walls[(i + 1) % 12].a_m) << i;
  }
  // Floor: main 24 x 4, branch 4 x 6, room 10 x 7.
  EXPECT_NEAR(polygon_area(sc.world, "outline"), 96.0 + 24.0 + 70.0, 1e-9);
  // The branch leaves the north (left) side of the main corridor.
  bool branch_left = false;
  for (const auto& w : sc.world.walls) {
    if (w.a_m == Eigen::Vector2d(8, 1.5) || w.b_m == Eigen::Vector2d(8, 1.5)) branch_left = true;
  }
  EXPECT_TRUE(branch_left);
}

TEST(Fixtures, HallHasOneWall25DegreesOffAxisAndClutterBelowAltitude) {
  const Scenario sc = load_scenario(kScenarios / "hall.yaml");
  int off_axis = 0, clutter = 0;
  for (const auto& w : sc.world.walls) {
    const Eigen::Vector2d d = w.b_m - w.a_m;
    const double deg = std::atan2(std::abs(d.y()), std::abs(d.x())) * 180 / std::numbers::pi;
    const double off = std::min({deg, std::abs(90 - deg)});
    if (w.id.rfind("outline", 0) == 0 && off > 1) {
      ++off_axis;
      EXPECT_NEAR(off, 25.0, 0.01);
    }
    if (w.height_m < sc.mission.altitude_m) {
      ++clutter;
      EXPECT_GE(w.height_m, 0.8);
      EXPECT_LE(w.height_m, 1.0);
    }
  }
  EXPECT_EQ(off_axis, 1);
  EXPECT_EQ(clutter, 6 * 4);  // six boxes, four faces each
  EXPECT_EQ(sc.laser, LaserModel::kUtm30lx);  // the paper's 30 m laser
  // The same hall with the short laser.
  const Scenario urg = load_scenario(kScenarios / "hall_urg04lx.yaml");
  EXPECT_EQ(urg.world_source.name, sc.world_source.name);
  EXPECT_EQ(urg.laser, LaserModel::kUrg04lx);
}

TEST(Fixtures, OfficeOpeningsAreWideEnoughAndDoorsAreNot) {
  const Scenario sc = load_scenario(kScenarios / "office.yaml");
  // Gaps along the corridor's two walls, from the corridor pieces' ends.
  auto gaps = [&](const std::string& prefix) {
    std::vector<std::pair<double, double>> spans;
    for (const auto& w : sc.world.walls) {
      if (w.id.rfind(prefix, 0) == 0) spans.emplace_back(w.a_m.x(), w.b_m.x());
    }
    std::sort(spans.begin(), spans.end());
    std::vector<double> out;
    for (std::size_t i = 1; i < spans.size(); ++i) out.push_back(spans[i].first - spans[i - 1].second);
    return out;
  };
  EXPECT_EQ(gaps("corridor_n_"), (std::vector<double>{4.0, 1.5}));
  EXPECT_EQ(gaps("corridor_s_"), (std::vector<double>{1.5, 4.0}));
  for (double g : gaps("corridor_n_")) EXPECT_GE(g, 1.2);  // a 1 m vehicle fits every door
}

TEST(Fixtures, TheFullFeatureScenarioCarriesEverything) {
  const Scenario sc = load_scenario(kScenarios / "room_pilot_faults.yaml");
  EXPECT_EQ(sc.world_source.file, sc.source_file);  // inline world
  EXPECT_EQ(sc.world_source.name, "small_room");
  EXPECT_EQ(sc.seed, 42u);
  EXPECT_EQ(sc.bit_rates.laser, 19200u);
  EXPECT_EQ(sc.bit_rates.vehicle, 38400u);
  EXPECT_EQ(sc.bit_rates.telemetry, 115200u);
  ASSERT_EQ(sc.vehicle_overrides.size(), 2u);
  EXPECT_DOUBLE_EQ(sc.vehicle_overrides.at("icam_mass_kg").value, 0.55);
  EXPECT_GT(sc.vehicle_overrides.at("icam_mass_kg").source.line, 0);
  ASSERT_EQ(sc.pilot.size(), 1u);
  EXPECT_DOUBLE_EQ(sc.pilot[0].take_over_s, 40);
  EXPECT_DOUBLE_EQ(sc.pilot[0].give_back_s, 50);
  ASSERT_EQ(sc.pilot[0].sticks.size(), 5u);
  EXPECT_DOUBLE_EQ(sc.pilot[0].sticks[1].u_yaw, 0.3);
  EXPECT_DOUBLE_EQ(sc.pilot[0].sticks[1].u_x, 0.0);  // unspecified sticks are centred
  ASSERT_EQ(sc.disturbances.gusts.size(), 1u);
  EXPECT_EQ(sc.disturbances.gusts[0].wind_mps, Eigen::Vector2d(0.5, 0));
  EXPECT_DOUBLE_EQ(sc.disturbances.wall_airflow.strength, 0.5);
  EXPECT_DOUBLE_EQ(*sc.disturbances.sensor_noise.laser_range_sigma_m, 0.01);
  EXPECT_FALSE(sc.disturbances.sensor_noise.barometer_drift_mps.has_value());
  // Faults come out in time order, whatever order the file lists them in.
  ASSERT_EQ(sc.faults.size(), 4u);
  EXPECT_EQ(sc.faults[0].kind, "drop_bytes");
  EXPECT_EQ(std::get<double>(sc.faults[0].params.at("count")), 12.0);
  EXPECT_EQ(sc.faults[1].kind, "cable_pull");
  EXPECT_DOUBLE_EQ(*sc.faults[1].duration_s, 2.0);
  EXPECT_EQ(std::get<std::string>(sc.faults[2].params.at("status")), "0E");
  EXPECT_EQ(std::get<std::string>(sc.faults[2].params.at("command")), "MD");
  for (std::size_t i = 1; i < sc.faults.size(); ++i) EXPECT_LE(sc.faults[i - 1].t_s, sc.faults[i].t_s);
  EXPECT_EQ(sc.mission.end.kind, EndKind::kTime);
  EXPECT_DOUBLE_EQ(sc.mission.end.after_s, 250);
  EXPECT_DOUBLE_EQ(sc.world.start_altitude_m, 0.0);
}

}  // namespace
}  // namespace rig::scenario
