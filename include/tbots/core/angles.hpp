#pragma once
// Angle helpers. The simulator wraps headings with a single +-2pi correction; wrap_pi() is the full wrap.
#include <cmath>
#include <numbers>

namespace tbots {

inline constexpr double Pi = std::numbers::pi;

constexpr double deg_to_rad(double deg) { return deg * Pi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / Pi; }

/// Angle wrapped into (-pi, pi].
inline double wrap_pi(double a) {
  a = std::fmod(a + Pi, 2.0 * Pi);
  if (a <= 0.0) a += 2.0 * Pi;
  return a - Pi;
}

/// One +-2pi correction, as the official simulator does (cbrobot.cpp): only for |a| < 3pi.
constexpr double wrap_once(double a) {
  if (a > Pi) return a - 2.0 * Pi;
  if (a < -Pi) return a + 2.0 * Pi;
  return a;
}

}  // namespace tbots
