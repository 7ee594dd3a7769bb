// Test-only scan generator: an analytic 2D world of wall segments, ray-cast from a pose,
// with seeded Gaussian range noise and dropouts. Gives the SLAM and heading tests scans
// whose true answer (pose, walls) is known exactly.
#pragma once
#include <cstdint>
#include <random>
#include <vector>

#include "target/slam/pose2.h"
#include "target/slam/scan.h"

namespace icam::slam::test {

struct Segment {
  double x0, y0, x1, y1;
};

struct World {
  std::vector<Segment> walls;
  void add(double x0, double y0, double x1, double y1) { walls.push_back({x0, y0, x1, y1}); }
  // Axis-aligned rectangle outline (four walls).
  void add_box(double x0, double y0, double x1, double y1);
  // Distance along the ray from (x, y) at world angle a to the nearest wall; < 0 for none.
  double cast(double x, double y, double a) const;
};

struct ScanSpec {
  uint16_t count = 271;
  double first_rad = -135.0 * 3.14159265358979 / 180.0;
  double step_rad = 3.14159265358979 / 180.0;
  uint16_t range_min_mm = 20;
  uint16_t range_max_mm = 30000;
  double noise_sigma_m = 0.01;
  double dropout_probability = 0.0;  // value replaced by an error code
  static ScanSpec utm30lx() { return {}; }
  static ScanSpec urg04lx() {
    ScanSpec s;
    s.count = 681;
    s.first_rad = -120.0 * 3.14159265358979 / 180.0;
    s.step_rad = 360.0 / 1024.0 * 3.14159265358979 / 180.0;
    s.range_max_mm = 4000;
    return s;
  }
  static ScanSpec sick180() {
    ScanSpec s;
    s.count = 181;
    s.first_rad = -90.0 * 3.14159265358979 / 180.0;
    s.range_max_mm = 8000;
    return s;
  }
};

// A scan with its own storage for the ranges.
struct SimScan {
  std::vector<uint16_t> range_mm;
  Scan scan;  // points into range_mm; do not copy a SimScan (use make_scan afresh)
  SimScan() = default;
  SimScan(const SimScan&) = delete;
  SimScan& operator=(const SimScan&) = delete;
};

// Fills out with the scan seen from the true pose (x, y, yaw) (beams cast at the instant).
void make_scan(const World& world, double x_m, double y_m, double yaw_rad, const ScanSpec& spec,
               std::mt19937& rng, uint32_t stamp_ms, SimScan& out);

// The ring corridor of the loop test: outer 15 x 11 m, central block 7 x 3 m, corridors 4 m
// wide, 144 m2 of floor, outer wall's lower-left corner at (-2, -2) so the path's start
// (0, 0) is in the corridor's middle.
World ring_world();

// A straight corridor along x: two side walls at y = +-half_width_m from x = from_x_m to
// to_x_m, nothing across it (its length is what scans cannot measure).
World corridor_world(double half_width_m, double from_x_m, double to_x_m);

}  // namespace icam::slam::test
