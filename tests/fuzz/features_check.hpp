// The feature helpers (coil_feature_*) called with fuzzed arguments, each
// call checked: the status contract, OK exactly when every argument is
// valid (else a status that one of the invalid arguments explains), and an
// output in the helper's range.  Used by fuzz_calls (op kOpFeature).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "coil/coil.h"
#include "fuzz_support.hpp"

namespace fuzz::features {

constexpr double kPi = 3.14159265358979323846;

// One operand: < 128 a small finite number (b - 64) / 8; 128..191 a special
// double; 192..255 a raw double.
inline double operand(Input& in) {
  uint8_t b = in.u8();
  if (b < 128) return (double(b) - 64.0) / 8.0;
  if (b < 192) return special_double(static_cast<uint8_t>(b - 128));
  return in.f64();
}

// The statuses a set of argument faults allows.
struct Faults {
  coil_status seen[8];
  unsigned n = 0;
  void add(bool fault, coil_status s) {
    if (fault && n < 8) seen[n++] = s;
  }
  void finite(double v) { add(!std::isfinite(v), COIL_ERR_BAD_VALUE); }
  bool allows(coil_status s) const {
    if (n == 0) return s == COIL_OK;
    for (unsigned i = 0; i < n; ++i)
      if (seen[i] == s) return true;
    return false;
  }
};

inline void require(const Faults& f, coil_status s, const char* call) {
  checked(s, nullptr, call);
  FUZZ_REQUIRE(f.allows(s), "%s returned %d (%s) for %u argument faults: %s", call, (int)s,
               coil_status_get_string(s), f.n, coil_error_get(nullptr));
}

inline bool is_label3(double v) { return v == -1.0 || v == 0.0 || v == 1.0; }

inline void run_one(Input& in) {
  uint8_t which = in.u8();
  bool null_out = (which & 0xF0) == 0xF0;
  double out = -12345.0;
  double* out_p = null_out ? nullptr : &out;
  switch (which % 4) {
    case 0: {
      double a = operand(in);
      Faults f;
      f.add(null_out, COIL_ERR_NULL_ARGUMENT);
      f.finite(a);
      coil_status s = coil_feature_wrap_angle(a, out_p);
      require(f, s, "coil_feature_wrap_angle");
      if (s == COIL_OK) {
        FUZZ_REQUIRE(out > -kPi && out <= kPi, "coil_feature_wrap_angle(%.17g) = %.17g", a, out);
        // The same direction: a - out is a whole number of turns (to within
        // the rounding of a's magnitude).
        double turns = (a - out) / (2 * kPi);
        double slack = 1e-9 + std::fabs(a) * 1e-15;
        FUZZ_REQUIRE(std::fabs(a) > 1e15 || std::fabs(turns - std::round(turns)) <= slack,
                     "coil_feature_wrap_angle(%.17g) = %.17g is not the same direction", a, out);
      }
      break;
    }
    case 1: {
      double before = operand(in), after = operand(in), dt = operand(in), band = operand(in);
      Faults f;
      f.add(null_out, COIL_ERR_NULL_ARGUMENT);
      f.finite(before);
      f.finite(after);
      f.finite(dt);
      f.add(std::isfinite(dt) && !(dt > 0), COIL_ERR_INVALID_ARGUMENT);
      f.finite(band);
      f.add(std::isfinite(band) && !(band >= 0), COIL_ERR_INVALID_ARGUMENT);
      coil_status s = coil_feature_classify_turn(before, after, dt, band, out_p);
      require(f, s, "coil_feature_classify_turn");
      if (s == COIL_OK)
        FUZZ_REQUIRE(is_label3(out), "coil_feature_classify_turn(%g, %g, %g, %g) = %g", before,
                     after, dt, band, out);
      break;
    }
    case 2: {
      double dx = operand(in), dy = operand(in), dt = operand(in), heading = operand(in),
             band = operand(in), half = operand(in);
      Faults f;
      f.add(null_out, COIL_ERR_NULL_ARGUMENT);
      f.finite(dx);
      f.finite(dy);
      f.finite(dt);
      f.add(std::isfinite(dt) && !(dt > 0), COIL_ERR_INVALID_ARGUMENT);
      f.finite(heading);
      f.finite(band);
      f.add(std::isfinite(band) && !(band >= 0), COIL_ERR_INVALID_ARGUMENT);
      f.finite(half);
      f.add(std::isfinite(half) && !(half >= 0 && half <= kPi), COIL_ERR_INVALID_ARGUMENT);
      coil_status s = coil_feature_classify_motion(dx, dy, dt, heading, band, half, out_p);
      require(f, s, "coil_feature_classify_motion");
      if (s == COIL_OK)
        FUZZ_REQUIRE(is_label3(out), "coil_feature_classify_motion(%g, %g, %g, %g, %g, %g) = %g",
                     dx, dy, dt, heading, band, half, out);
      break;
    }
    default: {
      uint8_t shape = in.u8();
      double x = operand(in), y = operand(in), heading = operand(in);
      coil_view_cone cone;
      std::memset(&cone, 0, sizeof cone);
      cone.struct_size = (shape & 0x30) == 0x30 ? 8 : sizeof cone;
      cone.reserved0 = (shape & 0xC0) == 0xC0 ? 1 : 0;
      cone.half_angle = operand(in);
      cone.ahead_half_angle = operand(in);
      cone.range = operand(in);
      uint32_t count = shape & 7;
      std::vector<double> xy(2 * count + 1);
      for (uint32_t i = 0; i < 2 * count; ++i) xy[i] = operand(in);
      bool null_cone = (shape & 0x0F) == 0x0F;
      bool null_targets = (shape & 0x0E) == 0x0C;
      bool null_index = shape & 8;
      int32_t index = -77;
      Faults f;
      f.add(null_out, COIL_ERR_NULL_ARGUMENT);
      f.add(null_cone, COIL_ERR_NULL_ARGUMENT);
      if (!null_cone) {
        f.add(cone.struct_size < sizeof cone, COIL_ERR_STRUCT_SIZE);
        f.add(cone.reserved0 != 0, COIL_ERR_INVALID_ARGUMENT);
        for (double h : {cone.half_angle, cone.ahead_half_angle}) {
          f.finite(h);
          f.add(std::isfinite(h) && !(h >= 0 && h <= kPi), COIL_ERR_INVALID_ARGUMENT);
        }
        f.finite(cone.range);
      }
      f.add(null_targets && count > 0, COIL_ERR_NULL_ARGUMENT);
      f.finite(x);
      f.finite(y);
      f.finite(heading);
      if (!null_targets)
        for (uint32_t i = 0; i < 2 * count; ++i) f.finite(xy[i]);
      coil_status s = coil_feature_classify_bearing(x, y, heading, null_cone ? nullptr : &cone,
                                                    null_targets ? nullptr : xy.data(), count,
                                                    out_p, null_index ? nullptr : &index);
      require(f, s, "coil_feature_classify_bearing");
      if (s != COIL_OK) break;
      FUZZ_REQUIRE(is_label3(out) || out == double(COIL_BEARING_NONE),
                   "coil_feature_classify_bearing: label %g", out);
      if (!null_index) {
        FUZZ_REQUIRE((index == -1) == (out == double(COIL_BEARING_NONE)),
                     "coil_feature_classify_bearing: label %g, target %d", out, index);
        FUZZ_REQUIRE(index >= -1 && index < static_cast<int32_t>(count),
                     "coil_feature_classify_bearing: target %d of %u", index, count);
      }
      break;
    }
  }
}

}  // namespace fuzz::features
