#pragma once
// Units at the edges: files and the command line speak degrees, the code radians (and SI units
// throughout, docs/model.md "Units").

namespace defvol {

inline constexpr double kPi = 3.14159265358979323846;
/// One degree in radians: `angle_deg * kDegree` is in radians.
inline constexpr double kDegree = kPi / 180.0;
/// One radian in degrees: `angle_rad * kDegreesPerRadian` is in degrees (the exact product the
/// outputs have always used: dividing by kDegree would round differently).
inline constexpr double kDegreesPerRadian = 180.0 / kPi;

}  // namespace defvol
