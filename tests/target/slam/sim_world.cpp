#include "tests/target/slam/sim_world.h"

#include <cmath>
#include <limits>

namespace icam::slam::test {

void World::add_box(double x0, double y0, double x1, double y1) {
  add(x0, y0, x1, y0);
  add(x1, y0, x1, y1);
  add(x1, y1, x0, y1);
  add(x0, y1, x0, y0);
}

double World::cast(double x, double y, double a) const {
  const double dx = std::cos(a), dy = std::sin(a);
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : walls) {
    const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
    const double den = dx * ey - dy * ex;
    if (std::fabs(den) < 1e-12) continue;
    const double wx = s.x0 - x, wy = s.y0 - y;
    const double t = (wx * ey - wy * ex) / den;   // along the ray
    const double u = (wx * dy - wy * dx) / den;   // along the segment
    if (t > 1e-9 && u >= 0.0 && u <= 1.0 && t < best) best = t;
  }
  return std::isinf(best) ? -1.0 : best;
}

void make_scan(const World& world, double x_m, double y_m, double yaw_rad, const ScanSpec& spec,
               std::mt19937& rng, uint32_t stamp_ms, SimScan& out) {
  std::normal_distribution<double> noise(0.0, spec.noise_sigma_m);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  out.range_mm.assign(spec.count, 0);
  for (uint16_t i = 0; i < spec.count; ++i) {
    const double a = yaw_rad + spec.first_rad + spec.step_rad * i;
    const double d = world.cast(x_m, y_m, a);
    uint16_t v = 1;  // "no echo" error code (below range_min_mm)
    if (d > 0.0) {
      const double r = d + noise(rng);
      const double mm = std::round(r * 1000.0);
      v = mm > spec.range_max_mm ? 1 : static_cast<uint16_t>(std::max(mm, 0.0));
    }
    if (spec.dropout_probability > 0.0 && unit(rng) < spec.dropout_probability) v = 7;
    out.range_mm[i] = v;
  }
  out.scan.range_mm = out.range_mm.data();
  out.scan.count = spec.count;
  out.scan.angle_first_rad = static_cast<float>(spec.first_rad);
  out.scan.angle_step_rad = static_cast<float>(spec.step_rad);
  out.scan.stamp_ms = stamp_ms;
  out.scan.range_min_mm = spec.range_min_mm;
  out.scan.range_max_mm = spec.range_max_mm;
}

World corridor_world(double half_width_m, double from_x_m, double to_x_m) {
  World w;
  w.add(from_x_m, -half_width_m, to_x_m, -half_width_m);
  w.add(from_x_m, half_width_m, to_x_m, half_width_m);
  return w;
}

World ring_world() {
  World w;
  w.add_box(-2.0, -2.0, 13.0, 9.0);
  w.add_box(2.0, 2.0, 9.0, 5.0);
  return w;
}

}  // namespace icam::slam::test
