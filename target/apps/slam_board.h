// The SLAM board's application: the Hokuyo driver, the laser heading, the orthogonal SLAM,
// wall sensing for the nav board, and telemetry to the ground station (the WLAN module sits
// on this board, because the map lives here: sending it from here costs no board-link
// bandwidth). One step(now) loop over its HAL, the same on a board and on the host.
//
// Rates: every scan (5 Hz with the default MD interval) gives a heading, a pose and a wall
// report (5 Hz to the nav board and to telemetry); every map_period_ms (1 Hz, the paper's
// rate) the scan also updates the map, unless the nav board says it is turning on the spot.
#pragma once
#include <stdint.h>

#include "protocol/boardlink/receiver.h"
#include "target/apps/period.h"
#include "target/apps/scan_health.h"
#include "target/apps/vehicle_yaw_gate.h"
#include "target/drivers/framed_port/framed_port.h"
#include "target/drivers/scip/scip_client.h"
#include "target/drivers/telemetry/map_publisher.h"
#include "target/drivers/telemetry/telemetry_client.h"
#include "target/hal/clock.h"
#include "target/hal/uart.h"
#include "target/heading/heading_estimator.h"
#include "target/nav/wall_sensing.h"
#include "target/slam/ortho_slam.h"

namespace icam::apps {

// Values of one scan the board can hold (compile time: it sizes the board's RAM). The board
// asks the UTM-30LX for 271 values (steps 0..1080 at cluster 4, 1 deg) and would ask the
// URG-04LX for at most 681 (steps 44..725 at cluster 1); 768 covers both. A laser
// configured for more values fails at connection (ScipClient kFailedGeometry, the driver's
// capacity is this one), and a longer scan handed to the modules is truncated and reported,
// never overrun.
constexpr uint16_t kScanCapacity = 768;
static_assert(drivers::ScipClient::kMaxValues <= kScanCapacity,
              "the scan scratch holds every value the driver can deliver");

// The board's parameter table. Each module keeps its own table; this one only says how
// they are combined.
struct SlamBoardParams {
  drivers::ScipClientParams laser{};
  heading::HeadingParams heading{};
  slam::SlamParams slam{};
  nav::WallSensingParams walls{};
  ScanHealthParams scan_health{};  // frozen ranges, stamps that do not advance
  uint32_t map_period_ms = 1000;     // ms, range [200, 5000]: the paper's 1 Hz map update
  // The map the flight keeps is checked at flight altitude. On the ground and while
  // climbing the laser's plane lies below the flight altitude and sweeps what the vehicle
  // will fly over (the hall's 0.9 m mat stack, 10 m off, was mapped as a wall from the ground
  // with the UTM-30LX: map max error 5.0 m). Once the nav board reports a phase at altitude
  // (hover, wall follow...), the next map update removes the lines its scan sees through
  // (OrthoSlam::confirm_map_at_next_update, slam/see_through.h): the clutter goes, the walls
  // keep what the ground scans measured. (Restarting the map from the pose reached instead,
  // or forcing that update at once, cost the office 0.005 m of mean and 0.03 m of max error.)
  // false: the ground map is kept whole.
  bool confirm_map_at_flight_altitude = true;
  float initial_yaw_rad = 0.0f;      // rad: the known start heading (the world frame's x axis)
  uint32_t nav_state_timeout_ms = 1000;  // ms: no NavState this long → assume not turning
  uint32_t stats_period_ms = 1000;   // ms: fault counters and mission status to telemetry
  // ms, range [0, 1000]: the scan period asked of the laser (MD's interval is derived from
  // the model's turn period: UTM-30LX 25 ms → interval 7, URG-04LX 100 ms → interval 1), so
  // the controllers get a pose at 5 Hz whichever laser is fitted. 0: laser.interval as given.
  uint32_t scan_period_ms = 200;
  // Predict each scan's heading from the previous one plus the vehicle's own (IMU) yaw change
  // reported in NavState, so the histogram's 90° ambiguity is resolved near the prediction
  // even in fast turns (target/heading README). false: continuity from the previous heading.
  bool predict_heading_from_vehicle = true;
  // The IMU yaw changes too fast for a turn are jumps, kept out of the prediction
  // (vehicle_yaw_gate.h; counted in vehicle_yaw_jumps).
  VehicleYawGateParams vehicle_yaw{};
  // Telemetry link: heartbeat 1000 ms, line idle 20 ms (a 106 B frame takes 18.4 ms at
  // 57600 bit/s, the slowest rate a scenario gives the link), ground station timeout 3000 ms.
  drivers::TelemetryClientParams telemetry{1000, 20, 3000};
};

class SlamBoard final : private boardlink::Handler {
 public:
  SlamBoard(const SlamBoardParams& params, hal::Uart& laser, hal::Uart& board_link,
            hal::Uart& telemetry, const hal::Clock& clock);
  SlamBoard(const SlamBoard&) = delete;
  SlamBoard& operator=(const SlamBoard&) = delete;

  void step();

  const slam::OrthoSlam& slam() const { return slam_; }
  const drivers::ScipClient& laser() const { return laser_; }
  const ScanHealth& scan_health() const { return scan_health_; }
  uint32_t slam_steps() const { return slam_steps_; }
  // Map lines the see-through check removed (confirm_map_at_flight_altitude), since power-up.
  uint32_t lines_seen_through() const { return lines_seen_through_; }
  // IMU yaw changes between scans too fast for a turn, kept out of the heading prediction.
  uint32_t vehicle_yaw_jumps() const { return vehicle_yaw_.jumps(); }
  uint32_t map_revision() const { return map_publisher_.revision(); }

 private:
  // boardlink::Handler
  void on_nav_state(const boardlink::NavState& m) override;
  void on_nav_faults(const boardlink::NavFaults& m) override { nav_faults_ = m; }

  void read_board_link();
  void process_scan(uint32_t now_ms);
  void send_invalid_pose(uint32_t stamp_ms);
  float predicted_yaw_rad(bool nav_fresh);
  void publish_map();
  void send_periodic(uint32_t now_ms);
  static telemetry::MapLineData to_wire(const slam::MapLine& line);
  // The scan scratch's points as the wall sensor's body-frame points (the same type).
  nav::ScanPoint* body_points() { return scan_scratch_.points; }

  SlamBoardParams params_;
  hal::Uart& board_uart_;
  hal::Uart& telemetry_uart_;
  const hal::Clock& clock_;
  // One scan's points, used in turn within process_scan(): the heading's body-frame points
  // (and their surface directions), then the SLAM's world-oriented points, then the wall
  // sensing's body-frame points. Each module fills it before use and keeps nothing in it
  // between scans. Declared before the modules that are given it.
  heading::HeadingStorage<kScanCapacity> scan_scratch_;
  drivers::ScipClient laser_;
  ScanHealth scan_health_;
  heading::HeadingEstimator heading_;
  slam::OrthoSlam slam_;
  nav::WallSensor wall_sensor_;
  boardlink::Receiver board_rx_;
  drivers::FramedPort board_tx_;  // the board link: whole frames out, idle line detected in
  drivers::TelemetryClient telemetry_;
  drivers::MapPublisher<slam::kMaxMapLines> map_publisher_;
  Period heartbeat_;
  Period stats_;

  boardlink::NavState nav_{};
  boardlink::NavFaults nav_faults_{};  // the nav board's latest counters, for telemetry
  uint32_t nav_rx_ms_ = 0;
  bool have_nav_ = false;
  uint32_t last_scan_stamp_ms_ = 0;  // the previous scan's stamp (the motion prior's dt)
  bool have_scan_stamp_ = false;
  uint32_t last_map_ms_ = 0;
  bool mapped_once_ = false;
  bool flight_map_confirmed_ = false;  // the map was confirmed at flight altitude (see the params)
  bool started_ = false;
  uint32_t slam_steps_ = 0;
  uint32_t last_cycle_us_ = 0;
  uint8_t heading_quality_ = 0;
  VehicleYawGate vehicle_yaw_;  // the IMU yaw changes between scans, jumps kept out
  uint32_t scans_used_ = 0;
  uint32_t lines_seen_through_ = 0;  // map lines removed by the see-through check (telemetry)
};

}  // namespace icam::apps
