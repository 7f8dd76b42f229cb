// Feature extraction helpers (DESIGN.md step 1): the coil_feature_* entry
// points.  Each checks its arguments, says what was wrong in the thread's
// error sentence, and never lets an exception out.
#include "features/features.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "api/guarded.hpp"
#include "api/struct_size.hpp"
#include "coil/coil.h"
#include "support/error.hpp"

namespace coil::features {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
}  // namespace

double wrap_angle(double angle) {
  // std::remainder is exact: the result is angle - n * kTwoPi with n the
  // nearest integer, so it lies in [-pi, pi]; -pi moves to pi.
  double r = std::remainder(angle, kTwoPi);
  if (r <= -kPi) r += kTwoPi;
  if (r > kPi) r = kPi;
  return r;
}

double turn_label(double heading_before, double heading_after, double dt, double dead_band) {
  // Wrap both first so that the difference of two large finite headings
  // cannot overflow.
  double turn = wrap_angle(wrap_angle(heading_after) - wrap_angle(heading_before));
  double rate = turn / dt;
  if (std::fabs(rate) <= dead_band) return 0.0;
  return rate < 0.0 ? 1.0 : -1.0;
}

double motion_label(double dx, double dy, double dt, double heading, double dead_band,
                    double forward_half_angle) {
  double speed = std::hypot(dx, dy) / dt;
  if (speed <= dead_band) return 0.0;
  double off = wrap_angle(std::atan2(dy, dx) - wrap_angle(heading));
  return std::fabs(off) <= forward_half_angle ? 1.0 : -1.0;
}

Bearing bearing(double x, double y, double heading, double half_angle, double ahead_half_angle,
                double range, const double* targets_xy, std::uint32_t count) {
  double facing = wrap_angle(heading);
  Bearing best{static_cast<double>(COIL_BEARING_NONE), -1};
  double best_abs = 0.0;
  double best_rel = 0.0;
  for (std::uint32_t i = 0; i < count; ++i) {
    double dx = targets_xy[2 * static_cast<std::size_t>(i)] - x;
    double dy = targets_xy[2 * static_cast<std::size_t>(i) + 1] - y;
    double rel = (dx == 0.0 && dy == 0.0) ? 0.0 : wrap_angle(std::atan2(dy, dx) - facing);
    double abs_rel = std::fabs(rel);
    if (abs_rel > half_angle) continue;
    if (range > 0.0 && !(std::hypot(dx, dy) <= range)) continue;
    if (best.index < 0 || abs_rel < best_abs) {
      best.index = static_cast<std::int32_t>(i);
      best_abs = abs_rel;
      best_rel = rel;
    }
  }
  if (best.index < 0) return best;
  if (best_abs <= ahead_half_angle) {
    best.label = static_cast<double>(COIL_BEARING_AHEAD);
  } else if (best_rel > 0.0) {
    best.label = static_cast<double>(COIL_BEARING_ANTICLOCKWISE);
  } else {
    best.label = static_cast<double>(COIL_BEARING_CLOCKWISE);
  }
  return best;
}

}  // namespace coil::features

namespace {

using coil::thread_error;

constexpr double kHalfTurn = 3.14159265358979323846;

// The C boundary's one guard (api/guarded.hpp), with the thread's sentence.
template <class Body>
coil_status guarded(const char* function, Body&& body) noexcept {
  return coil::api::guarded(thread_error(), function, std::forward<Body>(body));
}

coil_status null_argument(const char* function, const char* argument) {
  return thread_error().set(COIL_ERR_NULL_ARGUMENT, "{}: {} is NULL (must point to a {})", function,
                            argument, "writable result");
}

// COIL_OK if value is finite, else COIL_ERR_BAD_VALUE with a sentence.
coil_status check_finite(const char* function, const char* argument, double value) {
  if (std::isfinite(value)) return COIL_OK;
  return thread_error().set(COIL_ERR_BAD_VALUE, "{}: {} is {} (must be finite)", function, argument,
                            value);
}

coil_status check_dt(const char* function, double dt) {
  if (coil_status s = check_finite(function, "dt", dt); s != COIL_OK) return s;
  if (dt > 0.0) return COIL_OK;
  return thread_error().set(COIL_ERR_INVALID_ARGUMENT, "{}: dt is {} (must be > 0 seconds)",
                            function, dt);
}

coil_status check_dead_band(const char* function, double dead_band) {
  if (coil_status s = check_finite(function, "dead_band", dead_band); s != COIL_OK) return s;
  if (dead_band >= 0.0) return COIL_OK;
  return thread_error().set(COIL_ERR_INVALID_ARGUMENT, "{}: dead_band is {} (must be >= 0)",
                            function, dead_band);
}

// A half angle of a cone: finite, in [0, pi].
coil_status check_half_angle(const char* function, const char* argument, double value) {
  if (coil_status s = check_finite(function, argument, value); s != COIL_OK) return s;
  if (value >= 0.0 && value <= kHalfTurn) return COIL_OK;
  return thread_error().set(COIL_ERR_INVALID_ARGUMENT,
                            "{}: {} is {} (must be between 0 and pi radians)", function, argument,
                            value);
}

}  // namespace

extern "C" {

COIL_API coil_status coil_feature_wrap_angle(double angle, double* out) {
  return guarded("coil_feature_wrap_angle", [&]() -> coil_status {
    constexpr const char* fn = "coil_feature_wrap_angle";
    if (out == nullptr) return null_argument(fn, "out");
    if (coil_status s = check_finite(fn, "angle", angle); s != COIL_OK) return s;
    *out = coil::features::wrap_angle(angle);
    return COIL_OK;
  });
}

COIL_API coil_status coil_feature_classify_turn(double heading_before, double heading_after,
                                                double dt, double dead_band, double* out_label) {
  return guarded("coil_feature_classify_turn", [&]() -> coil_status {
    constexpr const char* fn = "coil_feature_classify_turn";
    if (out_label == nullptr) return null_argument(fn, "out_label");
    if (coil_status s = check_finite(fn, "heading_before", heading_before); s != COIL_OK) return s;
    if (coil_status s = check_finite(fn, "heading_after", heading_after); s != COIL_OK) return s;
    if (coil_status s = check_dt(fn, dt); s != COIL_OK) return s;
    if (coil_status s = check_dead_band(fn, dead_band); s != COIL_OK) return s;
    *out_label = coil::features::turn_label(heading_before, heading_after, dt, dead_band);
    return COIL_OK;
  });
}

COIL_API coil_status coil_feature_classify_motion(double dx, double dy, double dt, double heading,
                                                  double dead_band, double forward_half_angle,
                                                  double* out_label) {
  return guarded("coil_feature_classify_motion", [&]() -> coil_status {
    constexpr const char* fn = "coil_feature_classify_motion";
    if (out_label == nullptr) return null_argument(fn, "out_label");
    if (coil_status s = check_finite(fn, "dx", dx); s != COIL_OK) return s;
    if (coil_status s = check_finite(fn, "dy", dy); s != COIL_OK) return s;
    if (coil_status s = check_dt(fn, dt); s != COIL_OK) return s;
    if (coil_status s = check_finite(fn, "heading", heading); s != COIL_OK) return s;
    if (coil_status s = check_dead_band(fn, dead_band); s != COIL_OK) return s;
    if (coil_status s = check_half_angle(fn, "forward_half_angle", forward_half_angle);
        s != COIL_OK)
      return s;
    *out_label = coil::features::motion_label(dx, dy, dt, heading, dead_band, forward_half_angle);
    return COIL_OK;
  });
}

COIL_API coil_status coil_feature_classify_bearing(double x, double y, double heading,
                                                   const coil_view_cone* cone,
                                                   const double* targets_xy, uint32_t target_count,
                                                   double* out_label, int32_t* out_target_index) {
  return guarded("coil_feature_classify_bearing", [&]() -> coil_status {
    constexpr const char* fn = "coil_feature_classify_bearing";
    if (out_label == nullptr) return null_argument(fn, "out_label");
    if (cone == nullptr) {
      return thread_error().set(COIL_ERR_NULL_ARGUMENT,
                                "{}: cone is NULL (must point to a coil_view_cone)", fn);
    }
    if (coil_status s = coil::api::check_struct_size(
            cone, cone->struct_size,
            static_cast<std::uint32_t>(offsetof(coil_view_cone, range) + sizeof(cone->range)),
            sizeof(coil_view_cone), "cone->", "coil_view_cone", thread_error(), fn))
      return s;
    if (cone->reserved0 != 0) {
      return thread_error().set(COIL_ERR_INVALID_ARGUMENT, "{}: cone->reserved0 is {} (must be 0)",
                                fn, cone->reserved0);
    }
    if (targets_xy == nullptr && target_count > 0) {
      return thread_error().set(COIL_ERR_NULL_ARGUMENT,
                                "{}: targets_xy is NULL but target_count is {} (must point to "
                                "target_count (x, y) pairs)",
                                fn, target_count);
    }
    if (target_count > static_cast<uint32_t>(INT32_MAX)) {
      return thread_error().set(COIL_ERR_INVALID_ARGUMENT,
                                "{}: target_count is {} (must be at most {})", fn, target_count,
                                INT32_MAX);
    }
    if (coil_status s = check_finite(fn, "x", x); s != COIL_OK) return s;
    if (coil_status s = check_finite(fn, "y", y); s != COIL_OK) return s;
    if (coil_status s = check_finite(fn, "heading", heading); s != COIL_OK) return s;
    if (coil_status s = check_half_angle(fn, "cone->half_angle", cone->half_angle); s != COIL_OK)
      return s;
    if (coil_status s = check_half_angle(fn, "cone->ahead_half_angle", cone->ahead_half_angle);
        s != COIL_OK)
      return s;
    if (coil_status s = check_finite(fn, "cone->range", cone->range); s != COIL_OK) return s;
    for (uint32_t i = 0; i < target_count; ++i) {
      for (int k = 0; k < 2; ++k) {
        double v = targets_xy[2 * static_cast<size_t>(i) + static_cast<size_t>(k)];
        if (!std::isfinite(v)) {
          return thread_error().set(COIL_ERR_BAD_VALUE,
                                    "{}: targets_xy[{}], the {} of target {}, is {} (must be "
                                    "finite)",
                                    fn, 2 * static_cast<size_t>(i) + static_cast<size_t>(k),
                                    k == 0 ? "x" : "y", i, v);
        }
      }
    }
    coil::features::Bearing b =
        coil::features::bearing(x, y, heading, cone->half_angle, cone->ahead_half_angle,
                                cone->range, targets_xy, target_count);
    *out_label = b.label;
    if (out_target_index != nullptr) *out_target_index = b.index;
    return COIL_OK;
  });
}

}  // extern "C"
