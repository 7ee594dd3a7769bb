#include "target/slam/keyframes.h"

namespace icam::slam {

float AxisCorrection::at(float var_m2) const {
  const float span = now_var_m2 - from_var_m2;
  if (!(span > 0.0f)) return correction_m;  // no uncertainty gathered: all of it at once
  float share = (var_m2 - from_var_m2) / span;
  if (share < 0.0f) share = 0.0f;
  if (share > 1.0f) share = 1.0f;
  return correction_m * share;
}

void KeyframeChain::clear() {
  frames_.clear();
  next_seq_ = 0;
  stride_ = 1;
  thinned_ = 0;
}

void KeyframeChain::thin() {
  // Keep the keyframes on the doubled stride (the first among them) and the newest.
  stride_ *= 2;
  const uint16_t n = size();
  uint16_t out = 0;
  for (uint16_t i = 0; i + 1 < n; ++i) {
    if (frames_[i].seq % stride_ == 0) frames_[out++] = frames_[i];
  }
  frames_[out++] = frames_[n - 1];
  frames_.truncate(out);
  ++thinned_;
}

uint32_t KeyframeChain::push(float x_m, float y_m, float var_x_m2, float var_y_m2) {
  Keyframe k;
  k.seq = next_seq_++;
  k.x_m = x_m;
  k.y_m = y_m;
  k.var_x_m2 = var_x_m2;
  k.var_y_m2 = var_y_m2;
  // The newest keyframe is always held; one off the stride is held only until the next
  // (so the spacing stays even: every stride_ map updates, plus the newest).
  if (!frames_.empty() && frames_.back().seq % stride_ != 0) {
    frames_.back() = k;
    return k.seq;
  }
  if (frames_.full()) thin();
  if (!frames_.empty() && frames_.back().seq % stride_ != 0) {
    frames_.back() = k;  // thinning left the old newest off the new stride
    return k.seq;
  }
  (void)frames_.push_back(k);  // not full: thinned above
  return k.seq;
}

uint32_t KeyframeChain::unwrap(uint16_t anchor) const {
  const uint32_t newest = newest_seq();
  const uint16_t back = static_cast<uint16_t>(static_cast<uint16_t>(newest) - anchor);
  return back > newest ? 0 : newest - back;
}

float KeyframeChain::variance_at(uint32_t seq, bool world_x) const {
  if (frames_.empty()) return 0.0f;
  auto var = [world_x](const Keyframe& k) { return world_x ? k.var_x_m2 : k.var_y_m2; };
  if (seq <= frames_[0].seq) return var(frames_[0]);
  if (seq >= frames_.back().seq) return var(frames_.back());
  // Binary search for the last kept keyframe at or before seq.
  uint16_t lo = 0, hi = static_cast<uint16_t>(size() - 1);
  while (hi - lo > 1) {
    const uint16_t mid = static_cast<uint16_t>((lo + hi) / 2);
    if (frames_[mid].seq <= seq) lo = mid; else hi = mid;
  }
  const Keyframe& a = frames_[lo];
  const Keyframe& b = frames_[hi];
  const float t = static_cast<float>(seq - a.seq) / static_cast<float>(b.seq - a.seq);
  return var(a) + t * (var(b) - var(a));
}

void KeyframeChain::apply(const AxisCorrection& c) {
  for (Keyframe& k : frames_) {
    if (k.seq <= c.from_seq) continue;
    const float d = c.at(c.world_x ? k.var_x_m2 : k.var_y_m2);
    if (c.world_x) k.x_m += d; else k.y_m += d;
  }
}

}  // namespace icam::slam
