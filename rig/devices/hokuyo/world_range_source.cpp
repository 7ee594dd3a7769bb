#include "rig/devices/hokuyo/world_range_source.h"

#include <stdexcept>
#include <utility>

namespace rig::devices::hokuyo {

Surface surface_of(world::Material material) {
  switch (material) {
    case world::Material::plain: return Surface::kPlain;
    case world::Material::dark: return Surface::kDark;
    case world::Material::glass: return Surface::kGlass;
    case world::Material::reflector: return Surface::kReflector;
  }
  return Surface::kPlain;
}

RangeSource world_range_source(const world::RayCaster& caster, SensorPoseAt pose,
                               double max_range_m) {
  if (!pose) throw std::invalid_argument("world_range_source: no sensor pose");
  if (!(max_range_m > 0.0)) throw std::invalid_argument("world_range_source: max_range_m must be > 0");
  return [&caster, pose = std::move(pose), max_range_m](double t_s, double angle_rad) {
    const SensorPose p = pose(t_s);
    const world::RayHit hit =
        caster.cast({p.x_m, p.y_m}, p.z_m, p.yaw_rad + angle_rad, max_range_m);
    RangeSample s;
    s.hit = hit.hit;
    s.range_m = hit.range_m;
    s.surface = surface_of(hit.material);
    s.incidence_rad = hit.incidence_rad;
    return s;
  };
}

}  // namespace rig::devices::hokuyo
