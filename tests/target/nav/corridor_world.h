// Test-only 2D worlds of wall segments and a scan of them as the Hokuyo UTM-30LX would give
// it (270°, 0.25° steps, 30 m), in the body frame: synthetic input for the wall sensing.
#pragma once
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "target/nav/wall_sensing.h"

namespace icam::testing {

struct Segment {
  double x0, y0, x1, y1;
};

struct World {
  std::vector<Segment> walls;

  // An axis-aligned rectangle's four sides.
  void add_box(double x0, double y0, double x1, double y1) {
    walls.push_back({x0, y0, x1, y0});
    walls.push_back({x1, y0, x1, y1});
    walls.push_back({x1, y1, x0, y1});
    walls.push_back({x0, y1, x0, y0});
  }

  // Distance from (x, y) along direction angle to the nearest wall, or +inf.
  double ray(double x, double y, double angle) const {
    const double dx = std::cos(angle), dy = std::sin(angle);
    double best = std::numeric_limits<double>::infinity();
    for (const Segment& s : walls) {
      const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
      const double den = dx * ey - dy * ex;
      if (std::fabs(den) < 1e-12) continue;
      const double wx = s.x0 - x, wy = s.y0 - y;
      const double t = (wx * ey - wy * ex) / den;  // along the ray
      const double u = (wx * dy - wy * dx) / den;  // along the segment
      if (t > 1e-9 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
    }
    return best;
  }
};

struct ScanModel {
  double fov_rad = 270.0 * M_PI / 180.0;
  int rays = 1081;
  double max_range_m = 30.0;
  double noise_m = 0.0;  // range noise, standard deviation
};

// The URG-04LX (the hall's laser): 240° in 682 steps of 360°/1024, 5.6 m.
inline ScanModel urg04lx() {
  ScanModel sm;
  sm.rays = 682;
  sm.fov_rad = (sm.rays - 1) * 2.0 * M_PI / 1024.0;
  sm.max_range_m = 5.6;
  return sm;
}

// Body-frame points seen from pose (x, y, yaw). Rays without a return give no point.
inline std::vector<nav::ScanPoint> scan(const World& w, double x, double y, double yaw, const ScanModel& sm = {},
                                        std::mt19937* rng = nullptr) {
  std::vector<nav::ScanPoint> pts;
  pts.reserve(sm.rays);
  std::normal_distribution<double> noise(0.0, sm.noise_m > 0 ? sm.noise_m : 1.0);
  for (int i = 0; i < sm.rays; ++i) {
    const double a = -0.5 * sm.fov_rad + sm.fov_rad * i / (sm.rays - 1);
    double r = w.ray(x, y, yaw + a);
    if (!(r <= sm.max_range_m)) continue;
    if (sm.noise_m > 0 && rng != nullptr) r += noise(*rng);
    pts.push_back({static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a))});
  }
  return pts;
}

}  // namespace icam::testing
