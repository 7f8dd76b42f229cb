// Feature extraction helpers (DESIGN.md step 1): the coil_feature_* entry
// points.  Each checks its arguments, says what was wrong in the thread's
// error sentence, and never lets an exception out.
#include "features/features.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>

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

// The argument checks of one call, in the order they are made: the first
// that fails says what was wrong in the thread's sentence and its status is
// kept; the checks after it do nothing.
class Checks {
 public:
  explicit Checks(const char* function) : fn_(function) {}
  bool ok() const { return status_ == COIL_OK; }
  coil_status status() const { return status_; }

  // Finite, else COIL_ERR_BAD_VALUE.
  Checks& finite(const char* argument, double value) {
    if (ok() && !std::isfinite(value))
      status_ = thread_error().set(COIL_ERR_BAD_VALUE, "{}: {} is {} (must be finite)", fn_,
                                   argument, value);
    return *this;
  }

  // A time step: finite and > 0.
  Checks& dt(double value) {
    if (finite("dt", value).ok() && !(value > 0.0))
      status_ = thread_error().set(COIL_ERR_INVALID_ARGUMENT, "{}: dt is {} (must be > 0 seconds)",
                                   fn_, value);
    return *this;
  }

  // A dead band: finite and >= 0.
  Checks& dead_band(double value) {
    if (finite("dead_band", value).ok() && !(value >= 0.0))
      status_ = thread_error().set(COIL_ERR_INVALID_ARGUMENT, "{}: dead_band is {} (must be >= 0)",
                                   fn_, value);
    return *this;
  }

  // A half angle of a cone: finite, in [0, pi].
  Checks& half_angle(const char* argument, double value) {
    if (finite(argument, value).ok() && !(value >= 0.0 && value <= kHalfTurn))
      status_ = thread_error().set(COIL_ERR_INVALID_ARGUMENT,
                                   "{}: {} is {} (must be between 0 and pi radians)", fn_, argument,
                                   value);
    return *this;
  }

 private:
  const char* fn_;
  coil_status status_ = COIL_OK;
};

// The C boundary's one guard (api/guarded.hpp), with the thread's sentence,
// for a helper that writes its result through `out`: a NULL `out` is
// refused first, naming `out_name`; then body(checks) runs with the call's
// Checks.
template <class Out, class Body>
coil_status guarded(const char* function, const Out* out, const char* out_name,
                    Body&& body) noexcept {
  return coil::api::guarded(thread_error(), function, [&]() -> coil_status {
    if (out == nullptr) {
      return thread_error().set(COIL_ERR_NULL_ARGUMENT,
                                "{}: {} is NULL (must point to a writable result)", function,
                                out_name);
    }
    Checks checks(function);
    return body(checks);
  });
}

}  // namespace

extern "C" {

COIL_API coil_status coil_feature_wrap_angle(double angle, double* out) {
  return guarded("coil_feature_wrap_angle", out, "out", [&](Checks& check) -> coil_status {
    if (!check.finite("angle", angle).ok()) return check.status();
    *out = coil::features::wrap_angle(angle);
    return COIL_OK;
  });
}

COIL_API coil_status coil_feature_classify_turn(double heading_before, double heading_after,
                                                double dt, double dead_band, double* out_label) {
  return guarded(
      "coil_feature_classify_turn", out_label, "out_label", [&](Checks& check) -> coil_status {
        check.finite("heading_before", heading_before)
            .finite("heading_after", heading_after)
            .dt(dt)
            .dead_band(dead_band);
        if (!check.ok()) return check.status();
        *out_label = coil::features::turn_label(heading_before, heading_after, dt, dead_band);
        return COIL_OK;
      });
}

COIL_API coil_status coil_feature_classify_motion(double dx, double dy, double dt, double heading,
                                                  double dead_band, double forward_half_angle,
                                                  double* out_label) {
  return guarded(
      "coil_feature_classify_motion", out_label, "out_label", [&](Checks& check) -> coil_status {
        check.finite("dx", dx)
            .finite("dy", dy)
            .dt(dt)
            .finite("heading", heading)
            .dead_band(dead_band)
            .half_angle("forward_half_angle", forward_half_angle);
        if (!check.ok()) return check.status();
        *out_label =
            coil::features::motion_label(dx, dy, dt, heading, dead_band, forward_half_angle);
        return COIL_OK;
      });
}

COIL_API coil_status coil_feature_classify_bearing(double x, double y, double heading,
                                                   const coil_view_cone* cone,
                                                   const double* targets_xy, uint32_t target_count,
                                                   double* out_label, int32_t* out_target_index) {
  constexpr const char* fn = "coil_feature_classify_bearing";
  return guarded(fn, out_label, "out_label", [&](Checks& check) -> coil_status {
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
    check.finite("x", x)
        .finite("y", y)
        .finite("heading", heading)
        .half_angle("cone->half_angle", cone->half_angle)
        .half_angle("cone->ahead_half_angle", cone->ahead_half_angle)
        .finite("cone->range", cone->range);
    if (!check.ok()) return check.status();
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
