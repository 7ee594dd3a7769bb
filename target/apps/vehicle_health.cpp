#include "target/apps/vehicle_health.h"

#include <math.h>

namespace icam::apps {

namespace {
constexpr float kMsPerS = 1000.0f;
}  // namespace

VehicleHealth::VehicleHealth(const VehicleHealthParams& params) : params_(params) {}

void VehicleHealth::on_state(int32_t altitude_mm, int16_t climb_rate_mm_s, uint16_t battery_mv, uint32_t now_ms) {
  // Barometer: count readings equal to the one before; a changed one ends an episode.
  if (have_baro_ && altitude_mm == last_altitude_mm_ && climb_rate_mm_s == last_climb_mm_s_) {
    if (same_readings_ < UINT16_MAX) ++same_readings_;
    // baro_stuck_samples states carrying the same reading: samples − 1 repeats of the first.
    if (!baro_stuck_ && same_readings_ + 1u >= params_.baro_stuck_samples) {
      baro_stuck_ = true;
      ++counters_.baro_stuck;
    }
  } else {
    same_readings_ = 0;
    baro_stuck_ = false;
  }
  have_baro_ = true;
  last_altitude_mm_ = altitude_mm;
  last_climb_mm_s_ = climb_rate_mm_s;

  // Battery: first-order low-pass, timed by the board clock (states may come late or be lost).
  const float v = static_cast<float>(battery_mv);
  if (!have_battery_) {
    battery_filtered_mv_ = v;
    have_battery_ = true;
  } else {
    const float dt_s = static_cast<float>(now_ms - last_battery_ms_) / kMsPerS;
    const float alpha = params_.battery_filter_s > 0.0f ? dt_s / (params_.battery_filter_s + dt_s) : 1.0f;
    battery_filtered_mv_ += alpha * (v - battery_filtered_mv_);
  }
  last_battery_ms_ = now_ms;

  if (!battery_low_ && battery_filtered_mv_ < static_cast<float>(params_.battery_low_mv)) {
    battery_low_ = true;
    ++counters_.battery_low;
  } else if (battery_low_ &&
             battery_filtered_mv_ > static_cast<float>(params_.battery_low_mv + params_.battery_hysteresis_mv)) {
    battery_low_ = false;
  }
  if (battery_filtered_mv_ < static_cast<float>(params_.battery_critical_mv)) {
    if (!below_critical_) {
      below_critical_ = true;
      below_critical_since_ms_ = now_ms;
    }
    if (!battery_critical_ && now_ms - below_critical_since_ms_ >= params_.battery_critical_hold_ms) {
      battery_critical_ = true;  // latched: a battery that went critical is not trusted again
      ++counters_.battery_critical;
    }
  } else {
    below_critical_ = false;
  }
}

void VehicleHealth::on_period(bool manual, bool flying, uint32_t period_ms) {
  const bool pilot = manual && flying;
  if (pilot && !manual_) ++counters_.pilot_take_overs;
  if (pilot) counters_.pilot_manual_ms += period_ms;
  manual_ = pilot;
}

uint16_t VehicleHealth::battery_mv() const {
  if (!have_battery_ || !(battery_filtered_mv_ > 0.0f)) return 0;
  const long mv = lroundf(battery_filtered_mv_);
  return static_cast<uint16_t>(mv > UINT16_MAX ? UINT16_MAX : mv);
}

}  // namespace icam::apps
