// The laser a scenario fits, as the Hokuyo twin's model table (rig/devices/hokuyo) gives it:
// one source of truth for what the mission takes from the model (its reach: the ray caster's
// range and the map scoring's visibility), so a model's figures are not repeated here.
#pragma once
#include "rig/devices/hokuyo/hokuyo_model.h"
#include "rig/scenario/scenario.h"

namespace rig::sim {

// The model table of the scenario's laser. Every scenario::LaserModel has one (a model the
// scenario reader accepts but the twin does not know is a std::logic_error: a rig bug).
const devices::hokuyo::HokuyoModel& laser_model(scenario::LaserModel laser);

// m: the distance beyond which the model returns nothing (HokuyoModel::detect_limit_m).
double laser_reach_m(scenario::LaserModel laser);

}  // namespace rig::sim
