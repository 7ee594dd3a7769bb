// A line of the orthogonal floor plan, in the world frame fixed by the start pose.
#pragma once
#include <stdint.h>

namespace icam::slam {

// kX: the line runs parallel to the world x axis, at y = offset_m, from x = from_m to to_m.
// kY: parallel to the world y axis, at x = offset_m, from y = from_m to to_m.
enum class Axis : uint8_t { kX = 0, kY = 1 };

// Which ends of a line are real ends of the wall (a corner, or an edge seen against a
// farther background), as opposed to where the view of it stopped (field of view, range,
// an occluder). Real ends measure the position along the wall.
constexpr uint8_t kFromIsWallEnd = 0x01;
constexpr uint8_t kToIsWallEnd = 0x02;

struct MapLine {
  uint16_t id = 0;
  Axis axis = Axis::kX;
  uint8_t wall_ends = 0;  // kFromIsWallEnd | kToIsWallEnd
  float offset_m = 0.0f;
  float from_m = 0.0f;  // from_m <= to_m
  float to_m = 0.0f;
  uint16_t points = 0;  // scan points merged into it (saturates at 65535)
  // The keyframe that created it (low 16 bits of its seq, keyframes.h): a loop closure's
  // back-correction moves the line with that keyframe. A merge keeps the survivor's.
  uint16_t keyframe = 0;

  float length_m() const { return to_m - from_m; }
};

}  // namespace icam::slam
