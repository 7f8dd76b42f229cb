// Feature extraction (DESIGN.md step 1): the arithmetic behind the
// coil_feature_* helpers, without argument checks, so that the engine and the
// tests can reuse it.  The C entry points in features.cpp validate their
// arguments and then call these.
//
// Conventions: angles in radians, anticlockwise positive (x right, y up); a
// clockwise turn is label 1.
#pragma once

#include <cstdint>

namespace coil::features {

// angle wrapped into (-pi, pi].  angle must be finite.
double wrap_angle(double angle);

// 1 clockwise, -1 anticlockwise, 0 when |turn rate| <= dead_band.  dt > 0.
double turn_label(double heading_before, double heading_after, double dt, double dead_band);

// 0 when speed <= dead_band, 1 when the displacement is within
// forward_half_angle of heading, -1 otherwise.  dt > 0.
double motion_label(double dx, double dy, double dt, double heading, double dead_band,
                    double forward_half_angle);

struct Bearing {
  double label;        // COIL_BEARING_*
  std::int32_t index;  // chosen target, or -1
};

// The visible target nearest the centre of view (smallest |relative angle|,
// ties to the lower index).  A target is visible when |rel| <= half_angle
// and (range <= 0 or its distance <= range).  A target exactly at the
// observer's position has relative angle 0.  targets_xy holds count (x, y)
// pairs.
Bearing bearing(double x, double y, double heading, double half_angle, double ahead_half_angle,
                double range, const double* targets_xy, std::uint32_t count);

}  // namespace coil::features
