#include "tbots/navigation/pose_filter.hpp"

#include <Eigen/Dense>
#include <cassert>
#include <cmath>

namespace tbots::navigation {
namespace {

using State = PoseFilter::State;
using Covariance = PoseFilter::Covariance;

constexpr int X = 0;
constexpr int Y = 1;
constexpr int Th = 2;
constexpr int OL = 3;
constexpr int OR = 4;

// The simulator's deterministic part of one motion step (motor filter, then kinematics with the old heading).
void propagate_mean(State& s, MotorCommand command, bool collided) {
  const MotorCommand in = clamped(command);
  const double out_l = 0.5 * in.left + 0.5 * s(OL);
  const double out_r = 0.5 * in.right + 0.5 * s(OR);
  const double v = 0.5 * (out_l + out_r);
  const double w = out_r - out_l;
  if (!collided) {
    s(X) += v * std::cos(s(Th));
    s(Y) += v * std::sin(s(Th));
  }
  s(Th) = wrap_pi(s(Th) + w);
  s(OL) = out_l;
  s(OR) = out_r;
}

}  // namespace

Status PoseFilterConfig::validate() const {
  if (!(gps_sigma > 0.0) || gps_resolution < 0.0) return Error{"PoseFilterConfig", "gps_sigma must be > 0"};
  if (!(compass_sigma_rad > 0.0) || compass_resolution_rad < 0.0)
    return Error{"PoseFilterConfig", "compass_sigma_rad must be > 0"};
  if (compass_latency < 0 || compass_latency > 100)
    return Error{"PoseFilterConfig", "compass_latency must be in [0, 100]"};
  if (motor_noise < 0.0 || position_process_sigma < 0.0 || heading_process_sigma < 0.0 ||
      motor_process_sigma < 0.0)
    return Error{"PoseFilterConfig", "process sigmas must be >= 0"};
  if (!(initial_heading_sigma_rad > 0.0))
    return Error{"PoseFilterConfig", "initial_heading_sigma_rad must be > 0"};
  if (bootstrap_min_samples < 2 || !(bootstrap_min_spread > 0.0))
    return Error{"PoseFilterConfig", "bootstrap needs >= 2 samples and a spread > 0"};
  if (max_log_cycles < bootstrap_min_samples)
    return Error{"PoseFilterConfig", "max_log_cycles must be >= bootstrap_min_samples"};
  if (!(gps_reset_distance > 0.0)) return Error{"PoseFilterConfig", "gps_reset_distance must be > 0"};
  return ok_status();
}

PoseFilter::PoseFilter(PoseFilterConfig config) : config_(config) {
  assert(config_.validate().ok() && "PoseFilterConfig invalid");
}

void PoseFilter::predict(State& x, Covariance& p, MotorCommand command, bool collided) const {
  const MotorCommand in = clamped(command);
  const double out_l = 0.5 * in.left + 0.5 * x(OL);
  const double out_r = 0.5 * in.right + 0.5 * x(OR);
  const double v = 0.5 * (out_l + out_r);
  const double c = std::cos(x(Th));
  const double s = std::sin(x(Th));
  const double move = collided ? 0.0 : 1.0;

  Covariance f = Covariance::Identity();
  f(X, Th) = -move * v * s;
  f(Y, Th) = move * v * c;
  f(X, OL) = f(X, OR) = move * 0.25 * c;
  f(Y, OL) = f(Y, OR) = move * 0.25 * s;
  f(Th, OL) = -0.5;
  f(Th, OR) = 0.5;
  f(OL, OL) = 0.5;
  f(OR, OR) = 0.5;

  // The multiplicative motor noise enters each new output, and through it v and omega of this step.
  Eigen::Matrix<double, 5, 2> g;
  g << move * 0.5 * c, move * 0.5 * c,  //
      move * 0.5 * s, move * 0.5 * s,   //
      -1.0, 1.0,                        //
      1.0, 0.0,                         //
      0.0, 1.0;
  const double ql = config_.motor_noise * out_l;
  const double qr = config_.motor_noise * out_r;
  Eigen::Matrix2d qm = Eigen::Matrix2d::Zero();
  qm(0, 0) = ql * ql;
  qm(1, 1) = qr * qr;

  Covariance q = g * qm * g.transpose();
  const double qp = config_.position_process_sigma * config_.position_process_sigma;
  q(X, X) += qp;
  q(Y, Y) += qp;
  q(Th, Th) += config_.heading_process_sigma * config_.heading_process_sigma;
  q(OL, OL) += config_.motor_process_sigma * config_.motor_process_sigma;
  q(OR, OR) += config_.motor_process_sigma * config_.motor_process_sigma;

  p = f * p * f.transpose() + q;
  propagate_mean(x, command, collided);
}

void PoseFilter::update_gps(State& x, Covariance& p, Vec2 z) const {
  const double r =
      config_.gps_sigma * config_.gps_sigma + config_.gps_resolution * config_.gps_resolution / 12.0;
  const Eigen::Vector2d y(z.x - x(X), z.y - x(Y));
  if (y.norm() > config_.gps_reset_distance) {
    // A jump no motion explains (e.g. a GPS offset re-draw): restart the position, keep the heading.
    x(X) = z.x;
    x(Y) = z.y;
    p.row(X).setZero();
    p.row(Y).setZero();
    p.col(X).setZero();
    p.col(Y).setZero();
    p(X, X) = r;
    p(Y, Y) = r;
    return;
  }
  const Eigen::Matrix<double, 5, 2> ph = p.leftCols<2>();
  Eigen::Matrix2d s = p.topLeftCorner<2, 2>();
  s(0, 0) += r;
  s(1, 1) += r;
  const Eigen::Matrix<double, 5, 2> k = ph * s.inverse();
  x += k * y;
  x(Th) = wrap_pi(x(Th));
  Covariance ikh = Covariance::Identity();
  ikh.leftCols<2>() -= k;
  p = ikh * p * ikh.transpose() + r * k * k.transpose();
}

void PoseFilter::update_compass(State& x, Covariance& p, double z) const {
  const double r = config_.compass_sigma_rad * config_.compass_sigma_rad +
                   config_.compass_resolution_rad * config_.compass_resolution_rad / 12.0;
  const double y = wrap_pi(z - x(Th));
  const double s = p(Th, Th) + r;
  const State k = p.col(Th) / s;
  x += k * y;
  x(Th) = wrap_pi(x(Th));
  Covariance ikh = Covariance::Identity();
  ikh.col(Th) -= k;
  p = ikh * p * ikh.transpose() + r * k * k.transpose();
}

void PoseFilter::replay_from(std::size_t index) {
  assert(heading_known_);
  const double r =
      config_.gps_sigma * config_.gps_sigma + config_.gps_resolution * config_.gps_resolution / 12.0;
  for (std::size_t k = index; k < log_.size(); ++k) {
    Entry& e = log_[k];
    State x;
    Covariance p;
    if (k == 0 && front_is_start_) {
      assert(e.gps.has_value());
      x << e.gps->x, e.gps->y, wrap_pi(e.odometry(Th) + heading_offset_), e.odometry(OL), e.odometry(OR);
      p = Covariance::Zero();
      p(X, X) = r;
      p(Y, Y) = r;
      p(Th, Th) = heading_offset_sigma_ * heading_offset_sigma_;
      p(OL, OL) = p(OR, OR) = InitialMotorSigma * InitialMotorSigma;
    } else {
      x = k == 0 ? base_x_ : log_[k - 1].x;
      p = k == 0 ? base_p_ : log_[k - 1].p;
      for (int step = 0; step < e.motion_steps; ++step) {
        predict(x, p, e.command, e.collided && step == e.motion_steps - 1);
      }
      if (e.gps) update_gps(x, p, *e.gps);
    }
    if (e.compass_rad) update_compass(x, p, *e.compass_rad);
    e.x = x;
    e.p = 0.5 * (p + p.transpose());
  }
}

void PoseFilter::initialise_heading(double offset, double sigma) {
  heading_known_ = true;
  heading_offset_ = offset;
  heading_offset_sigma_ = sigma;
  replay_from(0);
}

void PoseFilter::try_bootstrap() {
  // Fit gps_k ~ p0 + R(alpha) * odometry_k over the log (2-D Procrustes): alpha is the heading offset.
  int n = 0;
  double ox = 0.0, oy = 0.0, gx = 0.0, gy = 0.0;
  for (const Entry& e : log_) {
    if (!e.gps) continue;
    ++n;
    ox += e.odometry(X);
    oy += e.odometry(Y);
    gx += e.gps->x;
    gy += e.gps->y;
  }
  if (n < config_.bootstrap_min_samples) return;
  ox /= n;
  oy /= n;
  gx /= n;
  gy /= n;
  double spread2 = 0.0, sum_dot = 0.0, sum_cross = 0.0;
  for (const Entry& e : log_) {
    if (!e.gps) continue;
    const Vec2 o{e.odometry(X) - ox, e.odometry(Y) - oy};
    const Vec2 g{e.gps->x - gx, e.gps->y - gy};
    spread2 += dot(o, o);
    sum_dot += dot(o, g);
    sum_cross += cross(o, g);
  }
  const double spread = std::sqrt(spread2 / n);
  if (spread < config_.bootstrap_min_spread) return;
  const double alpha = std::atan2(sum_cross, sum_dot);
  // The fit's own spread (plus margin for the odometry drift) seeds the replay, which then refines it.
  const double sigma = config_.gps_sigma / (spread * std::sqrt(static_cast<double>(n)));
  initialise_heading(alpha, std::max(3.0 * sigma, deg_to_rad(10.0)));
}

void PoseFilter::trim_log() {
  if (heading_known_) {
    const std::int64_t keep_from = cycle_ - config_.compass_latency - 1;
    while (log_.size() > 1 && log_[1].cycle <= keep_from) {
      base_x_ = log_.front().x;
      base_p_ = log_.front().p;
      front_is_start_ = false;
      log_.pop_front();
    }
  } else {
    while (static_cast<int>(log_.size()) > config_.max_log_cycles) log_.pop_front();
  }
}

void PoseFilter::step(const FilterInput& input) {
  const Tick steps_tick = last_tick_ ? std::max<Tick>(0, input.tick - *last_tick_) : 0;
  last_tick_ = input.tick;
  cycle_ += std::max<Tick>(1, steps_tick);
  const int steps = static_cast<int>(steps_tick);

  if (log_.empty()) {
    if (input.compass_rad) ++compass_dropped_;
    if (!input.gps) return;
    Entry e;
    e.cycle = cycle_;
    e.gps = input.gps;
    log_.push_back(e);
    first_cycle_ = cycle_;
    front_is_start_ = true;
    if (config_.initial_heading_rad)
      initialise_heading(*config_.initial_heading_rad, config_.initial_heading_sigma_rad);
    return;
  }

  Entry e;
  e.cycle = cycle_;
  e.motion_steps = steps;
  e.command = input.command;
  e.collided = input.collided && steps > 0;
  e.gps = input.gps;
  e.odometry = log_.back().odometry;
  for (int s = 0; s < steps; ++s) propagate_mean(e.odometry, e.command, e.collided && s == steps - 1);
  log_.push_back(e);
  // The first entry to recompute: the new one, or from a compass reading's cycle on (which includes it).
  std::optional<std::size_t> replay;
  if (heading_known_) replay = log_.size() - 1;

  if (input.compass_rad) {
    const std::int64_t described = cycle_ - config_.compass_latency;
    std::optional<std::size_t> at;
    if (described >= first_cycle_) {
      for (std::size_t k = log_.size(); k-- > 0;) {
        if (log_[k].cycle <= described) {
          at = k;
          break;
        }
      }
    }
    if (!at) {
      ++compass_dropped_;
    } else {
      ++compass_fused_;
      log_[*at].compass_rad = wrap_pi(*input.compass_rad);
      if (heading_known_) {
        replay = *at;
      } else {
        // The odometry heading is relative: offset = compass - odometry heading at the described cycle.
        initialise_heading(wrap_pi(*input.compass_rad - log_[*at].odometry(Th)), deg_to_rad(20.0));
      }
    }
  }
  if (replay) replay_from(*replay);
  if (!heading_known_) try_bootstrap();
  trim_log();
}

Pose2 PoseFilter::pose() const {
  assert(initialised());
  if (heading_known_) {
    const State& x = log_.back().x;
    return {{x(X), x(Y)}, x(Th)};
  }
  Vec2 sum;
  int n = 0;
  for (auto it = log_.rbegin(); it != log_.rend() && n < BootstrapAverage; ++it) {
    if (!it->gps) continue;
    sum += *it->gps;
    ++n;
  }
  return {sum / n, 0.0};
}

Eigen::Matrix3d PoseFilter::covariance() const {
  assert(initialised());
  if (heading_known_) return log_.back().p.topLeftCorner<3, 3>();
  const double r = config_.gps_sigma * config_.gps_sigma / BootstrapAverage;
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  c(0, 0) = c(1, 1) = r;
  c(2, 2) = Pi * Pi;
  return c;
}

double PoseFilter::heading_sigma() const {
  if (!initialised() || !heading_known_) return Pi;
  return std::sqrt(log_.back().p(Th, Th));
}

MotorCommand PoseFilter::motor_outputs() const {
  if (!initialised()) return {};
  const Entry& e = log_.back();
  const State& x = heading_known_ ? e.x : e.odometry;
  return {x(OL), x(OR)};
}

GpsAverageEstimator::GpsAverageEstimator(GpsAverageConfig config) : config_(config) {
  assert(config_.window >= 1 && "GpsAverageConfig window must be >= 1");
}

void GpsAverageEstimator::add(Vec2 gps) {
  samples_.push_back(gps);
  const auto w = static_cast<std::size_t>(config_.window);
  while (samples_.size() > 2 * w) samples_.pop_front();
  if (samples_.size() < 2 * w) return;
  Vec2 older;
  Vec2 newer;
  for (std::size_t i = 0; i < w; ++i) {
    older += samples_[i];
    newer += samples_[w + i];
  }
  const Vec2 d = (newer - older) / static_cast<double>(w);
  if (norm(d) >= config_.min_displacement) heading_rad_ = angle_of(d);
}

Vec2 GpsAverageEstimator::position() const {
  assert(!samples_.empty());
  const std::size_t n = std::min(samples_.size(), static_cast<std::size_t>(config_.window));
  Vec2 sum;
  for (std::size_t i = samples_.size() - n; i < samples_.size(); ++i) sum += samples_[i];
  return sum / static_cast<double>(n);
}

}  // namespace tbots::navigation
