// The mission's laser comes from the Hokuyo twin's model table: the scenario's laser names a
// model, and its reach is the one scip2.md gives ("Real sensors' values": the URG-04LX
// measures to DMAX 5600 mm; the UTM-30LX's accuracy is specified to 30 m, its DMAX of
// 60000 mm is beyond what it detects).
#include <gtest/gtest.h>

#include "rig/sim/laser_model.h"

using rig::scenario::LaserModel;

TEST(LaserModel, EachScenarioLaserIsTheTwinsModelOfThatName) {
  for (LaserModel m : {LaserModel::kUtm30lx, LaserModel::kUrg04lx})
    EXPECT_EQ(rig::sim::laser_model(m).name, rig::scenario::to_string(m));
  EXPECT_EQ(rig::sim::laser_model(LaserModel::kUtm30lx).modl, "UTM-30LX");
  EXPECT_EQ(rig::sim::laser_model(LaserModel::kUrg04lx).dmax_mm, 5600u);
}

TEST(LaserModel, ReachIsTheModelsDetectionLimit) {
  EXPECT_DOUBLE_EQ(rig::sim::laser_reach_m(LaserModel::kUtm30lx), 30.0);
  EXPECT_DOUBLE_EQ(rig::sim::laser_reach_m(LaserModel::kUrg04lx), 5.6);
  EXPECT_DOUBLE_EQ(rig::sim::laser_reach_m(LaserModel::kUrg04lx),
                   rig::sim::laser_model(LaserModel::kUrg04lx).detect_limit_m);
}
