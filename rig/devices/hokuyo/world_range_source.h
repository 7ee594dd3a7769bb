// The rig's world as the twin's RangeSource: each beam cast with rig/world's RayCaster from
// the sensor's pose at the beam's own emission time, the wall's material mapped to what the
// measurement model knows of surfaces. One adapter for every user (the mission, with the
// vehicle's pose history; `benchrig hokuyo --world`, with a parked sensor), so the two never
// disagree on geometry or materials. A library of its own (rig_devices_hokuyo_world): the
// twin itself stays free of rig/world (range_source.h).
#pragma once
#include <functional>

#include "rig/devices/hokuyo/range_source.h"
#include "rig/world/material.h"
#include "rig/world/ray_caster.h"

namespace rig::devices::hokuyo {

// Where the sensor is at one instant, world frame.
struct SensorPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;      // beam height: walls lower than this are passed over
  double yaw_rad = 0.0;  // the sensor's straight-ahead (step AFRT), counter-clockwise from x
};
using SensorPoseAt = std::function<SensorPose(double t_s)>;

Surface surface_of(world::Material material);

// Beams reach max_range_m at most (the model's detect_limit_m: beyond it nothing returns).
// The caster is borrowed: it must outlive the source, and whoever moves walls sync()s it.
RangeSource world_range_source(const world::RayCaster& caster, SensorPoseAt pose,
                               double max_range_m);

}  // namespace rig::devices::hokuyo
