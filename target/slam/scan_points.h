// The points of one scan in a buffer the caller owns. On the SLAM board one scratch buffer
// serves the heading estimator, then the SLAM, then the wall sensing, in turn within one
// scan (target/apps/slam_board.h): three buffers of their own would be 3 x 6 KiB of a 64 KiB
// board. The capacity is the caller's (the board's: what its laser is asked for); a scan
// with more valid values than fit is truncated and the module reports it, never overruns.
// Modules used on their own (tests, rig/replay, benchmarks) take a PointStorage of their
// own, full resolution by default (kFullScanPoints).
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "target/slam/point2.h"

namespace icam::slam {

// Values of a full-resolution scan: UTM-30LX steps 0..1080 at cluster 1. The capacity of
// the modules' own buffers when they run on their own (tests, replay, benchmarks); the
// board's capacity is its own (target/apps/slam_board.h).
constexpr uint16_t kFullScanPoints = 1081;

// Caller-owned storage for `capacity` points (not owned by whoever holds this).
struct PointScratch {
  Point2* points = nullptr;
  uint16_t capacity = 0;
};

// Storage for Capacity points, to hand out as a PointScratch.
template <uint16_t Capacity>
struct PointStorage {
  static_assert(Capacity > 0, "a point buffer holds at least one point");
  Point2 points[Capacity] = {};
  PointScratch scratch() { return PointScratch{points, Capacity}; }
};

// A vector of points over a PointScratch: a push that would overflow returns false and
// changes nothing (as icam::FixedVector, whose capacity is part of its type; here it is the
// buffer's).
class ScanPoints {
 public:
  ScanPoints() = default;  // no storage: capacity 0, every push refused
  explicit ScanPoints(PointScratch scratch)
      : items_(scratch.points), capacity_(scratch.points == nullptr ? 0 : scratch.capacity) {}

  size_t size() const { return size_; }
  size_t capacity() const { return capacity_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == capacity_; }
  void clear() { size_ = 0; }

  [[nodiscard]] bool push_back(const Point2& p) {
    if (size_ == capacity_) return false;
    items_[size_++] = p;
    return true;
  }

  Point2& operator[](size_t i) { return items_[i]; }
  const Point2& operator[](size_t i) const { return items_[i]; }
  Point2* begin() { return items_; }
  Point2* end() { return items_ + size_; }
  const Point2* begin() const { return items_; }
  const Point2* end() const { return items_ + size_; }
  Point2* data() { return items_; }
  const Point2* data() const { return items_; }

 private:
  Point2* items_ = nullptr;
  uint16_t capacity_ = 0;
  uint16_t size_ = 0;
};

// ScanPoints with a buffer of its own (tests, benchmarks: a scan built by hand). Not
// copyable: a copy would share the buffer.
template <uint16_t Capacity = kFullScanPoints>
class OwnedScanPoints : private PointStorage<Capacity>, public ScanPoints {
 public:
  OwnedScanPoints() : PointStorage<Capacity>(), ScanPoints(PointStorage<Capacity>::scratch()) {}
  OwnedScanPoints(const OwnedScanPoints&) = delete;
  OwnedScanPoints& operator=(const OwnedScanPoints&) = delete;
};

}  // namespace icam::slam
