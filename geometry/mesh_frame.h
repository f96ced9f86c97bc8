#pragma once
// The frame a mesh file states for its coordinates (up axis, length unit), and how loadMesh
// brought it into defvol's world: +Z up, metres.

#include <string>

#include "core/result.h"

namespace defvol {

enum class UpAxis { kUnstated, kX, kY, kZ };

struct MeshFrame {
  std::string format;             ///< "COLLADA", "glTF", or the extension in capitals ("OBJ")
  UpAxis up = UpAxis::kUnstated;  ///< the up axis of the file's coordinates; kUnstated: none
  bool up_by_default = false;     ///< up was not written in the file but is its format's rule
                                  ///< (glTF: +Y; COLLADA without <up_axis>: Y_UP)
  double unit = 1.0;              ///< metres per file unit (COLLADA <unit meter>), 1 otherwise
  bool unit_stated = false;       ///< the file wrote its unit
};

/// The up axis and unit a COLLADA file's top-level <asset> states (Y_UP and 1 m where it is
/// silent, as the COLLADA 1.4 spec defaults them).
/// Errors: the file cannot be read, or <up_axis> or <unit meter> holds something else.
Result<MeshFrame> readColladaFrame(const std::string& path);

/// One line for people: the format, the up axis and unit read, and what was done to them, e.g.
/// "COLLADA, Z_UP, unit 1 m (as read)", "COLLADA, Z_UP, no unit (taken as metres)" or
/// "COLLADA, Y_UP turned to Z up, unit 0.01 m → scaled to metres".
std::string describe(const MeshFrame& frame);

}  // namespace defvol
