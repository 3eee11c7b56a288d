#pragma once
// Pose estimation in the GPS frame from GPS (noisy, every cycle), a delayed compass and the agent's own
// motor commands (PROTOCOL.md 5.2, 5.3, 6.3, 6.4).
//
// PoseFilter: an EKF over (x, y, theta, out_left, out_right). Prediction uses the simulator's motor filter
// (out = in/2 + out_prev/2, 1.5 % multiplicative noise as process noise) and its kinematics (translation
// with the old heading, none in a collision step). GPS updates every cycle; a compass reading describes the
// state `compass_latency` cycles earlier, so the filter keeps a short log of cycles and re-runs the EKF
// from the described cycle when such a reading arrives (exact for a linear model, EKF-relinearised here).
// Without a start heading and before the first compass, the heading is found by fitting the odometry
// track to the GPS track (2-D Procrustes), then the whole log is replayed.
//
// GpsAverageEstimator: the "paper" baseline, position = moving average of GPS, heading = direction of the
// difference of two consecutive moving averages.
#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "tbots/core/result.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/navigation/nav_types.hpp"

namespace tbots::navigation {

struct PoseFilterConfig {
  double gps_sigma = 0.5;                           ///< per axis per cycle, units (GPSLinNoise)
  double gps_resolution = 0.1;                      ///< rounding step of GPS values, units
  double compass_sigma_rad = deg_to_rad(2.0);       ///< CompassNoise
  double compass_resolution_rad = deg_to_rad(1.0);  ///< compass values are whole degrees
  int compass_latency = 4;                          ///< cycles between measuring and reporting (V22: 4)
  double motor_noise = 0.015;                 ///< relative std-dev of each motor output (MotorsNoise/100)
  double position_process_sigma = 0.002;      ///< unmodelled motion per cycle, units
  double heading_process_sigma = 0.001;       ///< unmodelled rotation per cycle, radians
  double motor_process_sigma = 1e-4;          ///< unmodelled motor output change per cycle, power units
  std::optional<double> initial_heading_rad;  ///< a known start heading (e.g. from the grid), if any
  double initial_heading_sigma_rad = deg_to_rad(5.0);  ///< its uncertainty
  double bootstrap_min_spread = 1.0;  ///< RMS odometry spread (units) to fix heading by GPS alone
  int bootstrap_min_samples = 12;     ///< GPS samples needed for that fit
  int max_log_cycles = 400;           ///< cycles kept while the heading is still unknown
  double gps_reset_distance = 10.0;   ///< GPS innovation (units) that re-initialises position
  /// Ranges: sigmas > 0 (process sigmas >= 0), latency in [0, 100], sample counts >= 2.
  [[nodiscard]] Status validate() const;
};

/// One Measures cycle as the filter sees it.
struct FilterInput {
  Tick tick = 0;                      ///< Measures Time; motion happened iff it advanced
  MotorCommand command;               ///< motor inputs in force during the motion step(s) that led here
  bool collided = false;              ///< collision flag of this Measures (no translation in the last step)
  std::optional<Vec2> gps;            ///< GPS X, Y (GPS frame)
  std::optional<double> compass_rad;  ///< compass value; describes the heading compass_latency cycles ago
};

class PoseFilter {
 public:
  using State = Eigen::Matrix<double, 5, 1>;
  using Covariance = Eigen::Matrix<double, 5, 5>;

  /// Precondition: config.validate() is ok.
  explicit PoseFilter(PoseFilterConfig config = {});

  /// Feed one cycle. Must be called for every Measures from registration on (the cycle count dates the
  /// delayed compass; readings that describe cycles before the first call are FIFO defaults and dropped).
  void step(const FilterInput& input);

  /// True once a GPS reading has been seen (pose() is meaningful).
  [[nodiscard]] bool initialised() const { return !log_.empty(); }
  /// True once the heading is known (start heading, compass or GPS-track fit).
  [[nodiscard]] bool heading_known() const { return heading_known_; }
  /// Latest estimate; heading 0 while !heading_known(). Precondition: initialised().
  [[nodiscard]] Pose2 pose() const;
  /// Covariance of (x, y, theta); theta variance is pi^2 while the heading is unknown.
  [[nodiscard]] Eigen::Matrix3d covariance() const;
  /// Standard deviation of the heading, radians.
  [[nodiscard]] double heading_sigma() const;
  /// Estimated motor outputs (left, right), power units.
  [[nodiscard]] MotorCommand motor_outputs() const;
  /// Full 5-state estimate and covariance. Precondition: initialised() and heading_known().
  [[nodiscard]] const State& state() const { return log_.back().x; }
  [[nodiscard]] const Covariance& state_covariance() const { return log_.back().p; }
  /// Compass readings fused so far / dropped (before the first cycle or too old for the log).
  [[nodiscard]] int compass_fused() const { return compass_fused_; }
  [[nodiscard]] int compass_dropped() const { return compass_dropped_; }

 private:
  struct Entry {
    std::int64_t cycle = 0;  // own cycle count (advances by max(1, tick delta))
    int motion_steps = 0;    // simulator motion steps since the previous entry
    MotorCommand command;
    bool collided = false;
    std::optional<Vec2> gps;
    std::optional<double> compass_rad;  // reading that describes this entry's state
    State odometry = State::Zero();     // dead-reckoned (x, y, theta, oL, oR) from the log start, heading 0
    State x = State::Zero();            // posterior
    Covariance p = Covariance::Zero();
  };

  void predict(State& x, Covariance& p, MotorCommand command, bool collided) const;
  void update_gps(State& x, Covariance& p, Vec2 z) const;
  void update_compass(State& x, Covariance& p, double z) const;
  void replay_from(std::size_t index);
  void try_bootstrap();
  void initialise_heading(double heading_at_front, double sigma);
  void trim_log();

  static constexpr double InitialMotorSigma = 0.005;  // outputs are 0 at registration
  static constexpr int BootstrapAverage = 3;          // GPS samples averaged while the heading is unknown

  PoseFilterConfig config_;
  std::deque<Entry> log_;
  double heading_offset_ = 0.0;  // heading = odometry heading + offset (known once heading_known_)
  double heading_offset_sigma_ = Pi;
  State base_x_ = State::Zero();  // posterior just before log_.front() (when front is not the first)
  Covariance base_p_ = Covariance::Zero();
  bool front_is_start_ = true;  // log_.front() is the initialisation cycle
  bool heading_known_ = false;
  std::optional<Tick> last_tick_;
  std::int64_t cycle_ = -1;
  std::int64_t first_cycle_ = 0;
  int compass_fused_ = 0;
  int compass_dropped_ = 0;
};

struct GpsAverageConfig {
  int window = 5;                  ///< GPS samples per moving average
  double min_displacement = 0.05;  ///< below this the previous heading is kept, units
};

/// The baseline estimator (moving averages of raw GPS). heading() is 0 until two full windows were seen.
class GpsAverageEstimator {
 public:
  explicit GpsAverageEstimator(GpsAverageConfig config = {});
  /// Feed one GPS reading.
  void add(Vec2 gps);
  /// Moving average of the last `window` readings (precondition: at least one reading).
  [[nodiscard]] Vec2 position() const;
  /// Direction from the previous window's average to the last window's average, radians.
  [[nodiscard]] double heading_rad() const { return heading_rad_; }

 private:
  GpsAverageConfig config_;
  std::deque<Vec2> samples_;  // last 2 * window readings
  double heading_rad_ = 0.0;
};

}  // namespace tbots::navigation
