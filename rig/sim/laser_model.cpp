#include "rig/sim/laser_model.h"

#include <stdexcept>
#include <string>

namespace rig::sim {

const devices::hokuyo::HokuyoModel& laser_model(scenario::LaserModel laser) {
  const char* name = scenario::to_string(laser);
  const devices::hokuyo::HokuyoModel* model = devices::hokuyo::find_model(name);
  if (model == nullptr) throw std::logic_error(std::string("the Hokuyo twin has no model '") + name + "'");
  return *model;
}

double laser_reach_m(scenario::LaserModel laser) { return laser_model(laser).detect_limit_m; }

}  // namespace rig::sim
