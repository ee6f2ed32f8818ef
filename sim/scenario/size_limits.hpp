#pragma once
// Accepted sizes and coordinates of the hand-read geometry (bounds, furniture, objects): finite ranges that the
// physics (Box2D works in floats, tuned for bodies of 0.1 to 10 m), the camera and the mission's planning grid
// can simulate, so a value outside them is refused where it is written instead of failing the run.
#include <cstddef>

#include "core/common/config_fields.hpp"

namespace smartobj::sim::scenario {

// A float resolves 0.1 mm at 1 km: farther out, positions lose the precision the odometry and radio need.
inline constexpr core::config::Range kCoordinateRange = core::config::Range::between(-1000.0, 1000.0);
// Side of world.bounds: the mission plans on a 0.1 m grid, 4 million cells at 200 m x 200 m.
inline constexpr double kMaxBoundsSideM = 200.0;
// Footprint of a piece of furniture (a side, in m): from a stool's leg to a long counter.
inline constexpr core::config::Range kFurnitureSizeRange = core::config::Range::between(0.05, 20.0);
// Footprint of an object (a side or a diameter, in m): something the robot can find and the camera can frame.
inline constexpr core::config::Range kObjectSizeRange = core::config::Range::between(0.01, 5.0);
// Smart objects (motes) in one scenario: every packet reaches every mote's radio and the EKF's covariance grows
// with the square of the motes mapped, so the cost grows faster than the count (one core, 20 s of a route past
// them: 8 s for 64 motes, 51 s for 256); 65,000 would neither end nor fit in memory.
inline constexpr std::size_t kMaxMotes = 256;
// Pixels of the camera (width x height): every reference view of a descriptor cloud and every mission frame is
// rendered in software and described at this size. Full HD, 6.75 times the default 640 x 480.
inline constexpr long kMaxCameraPixels = 1920L * 1080L;

}  // namespace smartobj::sim::scenario
