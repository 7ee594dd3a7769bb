// Negative evidence against a map line: the scan's rays pass through where the line should
// be. The SLAM board's first map at flight altitude uses it (OrthoSlam::
// confirm_map_at_next_update): from the ground and while climbing the laser's plane is
// below the flight altitude and maps clutter the vehicle flies over (boxes 0.8-1.0 m high);
// at 1.4 m the same rays pass above it and end on the wall behind. A line the scan merely
// does not see (out of reach, occluded, too short to fit this time) has no rays through it
// and stays, with what the ground scans measured.
#pragma once
#include <stdint.h>

#include "target/slam/line_map.h"
#include "target/slam/scan_points.h"
#include "target/slam/slam_params.h"

namespace icam::slam {

// Removes the map lines the scan sees through: at least see_through_min_rays rays cross the
// line within its extent and end more than see_through_margin_m beyond it, and more rays do
// so than end on it (within the margin). points: the scan's points centred on the vehicle,
// in world orientation (preprocess()); x_m, y_m: the vehicle's position. A line closer to
// the vehicle than the margin is kept (no ray can be told to pass it). Returns how many
// lines went (each noted removed in the map's journal).
uint16_t remove_seen_through(LineMap& map, const ScanPoints& points, float x_m, float y_m,
                             const SlamParams& params);

}  // namespace icam::slam
