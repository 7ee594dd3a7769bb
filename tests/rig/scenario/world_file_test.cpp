// load_world_file: a world file on its own (what `benchrig hokuyo --world` reads), with the
// scenario reader's errors: file, line and key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "rig/scenario/scenario_loader.h"

namespace rig::scenario {
namespace {

std::filesystem::path write_temp(const std::string& tag, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("world_file_" + tag + "_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(p) << text;
  return p;
}

TEST(WorldFile, LoadsTheShippedRoom) {
  const WorldFile w = load_world_file(std::string(ICAM_SOURCE_DIR) + "/fixtures/worlds/room.yaml");
  EXPECT_EQ(w.source.name, "room");
  ASSERT_EQ(w.world.walls.size(), 4u);  // a closed polyline of four corners
  EXPECT_EQ(w.world.walls[0].a_m, Eigen::Vector2d(-1.5, 1.5));
  EXPECT_EQ(w.world.walls[0].b_m, Eigen::Vector2d(6.5, 1.5));
  EXPECT_DOUBLE_EQ(w.world.start.x_m, 0.0);
  EXPECT_DOUBLE_EQ(w.world.start.yaw_rad, 0.0);
  ASSERT_EQ(w.source.wall_sources.size(), 4u);
  EXPECT_EQ(w.source.wall_sources[0].line, 8);  // where its points are written
}

TEST(WorldFile, EveryShippedWorldLoads) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(ICAM_SOURCE_DIR) + "/fixtures/worlds")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(load_world_file(e.path())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 6);
}

TEST(WorldFile, AMissingFileIsNamed) {
  try {
    load_world_file("/no/such/world.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "/no/such/world.yaml");
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("cannot read"), std::string::npos) << e.what();
  }
}

TEST(WorldFile, AnErrorNamesFileLineAndKey) {
  const auto p = write_temp("bad", "name: w\nwalls:\n  - {id: a, points_m: [[0, 0], [4, 0]], height_m: tall}\n"
                                   "start: {position_m: [1, 1], yaw_deg: 0}\n");
  try {
    load_world_file(p);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), p.string());
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key_path(), "walls[0].height_m");
  }
  std::filesystem::remove(p);
}

TEST(WorldFile, UnknownKeysAndNotAMapAreErrors) {
  const auto unknown = write_temp("unknown", "name: w\nwals: []\n");
  EXPECT_THROW(load_world_file(unknown), ScenarioError);
  const auto list = write_temp("list", "- 1\n- 2\n");
  EXPECT_THROW(load_world_file(list), ScenarioError);
  const auto yaml = write_temp("yaml", "name: [w\n");
  try {
    load_world_file(yaml);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid YAML"), std::string::npos) << e.what();
  }
  for (const auto& p : {unknown, list, yaml}) std::filesystem::remove(p);
}

}  // namespace
}  // namespace rig::scenario
