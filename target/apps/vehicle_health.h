// The nav board's checks of what the vehicle reports over the quad link: a frozen barometer,
// a sagging battery, and the pilot taking the sticks. Fed every new VehicleState (20 Hz) and
// every control period (5 Hz); counts each fault once per episode and says what holds now.
//
// Barometer stuck — why this criterion: the AR100B's barometer is noisy (a MEMS sensor, about
// 0.08 m rms per 20 Hz sample, and 0.05 m/s on its climb rate; rig/devices/ar100b) and goes
// on the wire in whole millimetres, so two live readings in a row are the same only by
// chance (about 1 in 300 for the altitude alone, and the climb rate must match as well).
// Readings identical in altitude_mm and climb_rate_mm_s for baro_stuck_samples states in a
// row are a frozen sensor, whatever the vehicle does. It needs no model of the vehicle's
// response to a climb command (the altitude loop's command is near zero in level flight,
// exactly when a frozen reading is most dangerous, and a laser altimeter the ICAM does not
// have), and it finds the freeze in level flight, where "commanded to climb but the altitude
// does not move" would wait for the first climb. One changed reading ends the episode.
//
// Battery (3S LiPo): the voltage is low-passed over battery_filter_s so that a load spike (a
// climb) is not a fault; below battery_low_mv it is reported (an episode ends above low +
// hysteresis); below battery_critical_mv for battery_critical_hold_ms it is critical, latched:
// the nav board ends the mission and holds where the vehicle is. The critical level sits
// above the vehicle's own low-battery failsafe (9.9 V, quad link README), so the ICAM ends
// the mission in its own controlled hover before the vehicle takes over.
//
// Pilot: a take-over is the pilot's override beginning while a mission runs; the time in
// manual is summed per control period.
#pragma once
#include <stdint.h>

namespace icam::apps {

struct VehicleHealthParams {
  uint16_t baro_stuck_samples = 10;      // states, range [3, 200]: 0.5 s at the 20 Hz state rate
  float battery_filter_s = 2.0f;         // s, range [0, 10]: time constant of the voltage low-pass
  uint16_t battery_low_mv = 10500;       // mV, range [6000, 20000]: 3.5 V per cell, reported
  uint16_t battery_critical_mv = 10200;  // mV, range [6000, 20000], < low: 3.4 V per cell, ends the mission
  uint16_t battery_hysteresis_mv = 200;  // mV, range [0, 2000]: above low + this ends a low episode
  uint32_t battery_critical_hold_ms = 2000;  // ms, range [0, 30000]: below critical this long
};

struct VehicleHealthCounters {
  uint32_t baro_stuck = 0;        // episodes
  uint32_t battery_low = 0;       // episodes
  uint32_t battery_critical = 0;  // 0 or 1 (latched)
  uint32_t pilot_take_overs = 0;
  uint32_t pilot_manual_ms = 0;   // ms, summed over control periods in manual
};

class VehicleHealth {
 public:
  explicit VehicleHealth(const VehicleHealthParams& params = {});

  // One new VehicleState: its altitude and climb rate (as on the wire), its battery voltage,
  // and the board's clock when it arrived.
  void on_state(int32_t altitude_mm, int16_t climb_rate_mm_s, uint16_t battery_mv, uint32_t now_ms);
  // One control period of period_ms; manual: the pilot has the sticks; flying: a mission runs.
  void on_period(bool manual, bool flying, uint32_t period_ms);

  bool baro_stuck() const { return baro_stuck_; }
  bool battery_low() const { return battery_low_; }
  bool battery_critical() const { return battery_critical_; }
  bool manual() const { return manual_; }
  // mV: the filtered voltage (0 before the first state).
  uint16_t battery_mv() const;
  const VehicleHealthCounters& counters() const { return counters_; }

 private:
  VehicleHealthParams params_;
  VehicleHealthCounters counters_;
  // barometer
  bool have_baro_ = false;
  int32_t last_altitude_mm_ = 0;
  int16_t last_climb_mm_s_ = 0;
  uint16_t same_readings_ = 0;  // consecutive states equal to the one before
  bool baro_stuck_ = false;
  // battery
  bool have_battery_ = false;
  float battery_filtered_mv_ = 0.0f;
  uint32_t last_battery_ms_ = 0;
  uint32_t below_critical_since_ms_ = 0;
  bool below_critical_ = false;
  bool battery_low_ = false;
  bool battery_critical_ = false;
  // pilot
  bool manual_ = false;
};

}  // namespace icam::apps
