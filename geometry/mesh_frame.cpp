#include "geometry/mesh_frame.h"

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/parse_number.h"

namespace defvol {

namespace {

const char* axisName(UpAxis a) {
  switch (a) {
    case UpAxis::kX:
      return "X_UP";
    case UpAxis::kY:
      return "Y_UP";
    case UpAxis::kZ:
      return "Z_UP";
    case UpAxis::kUnstated:
      break;
  }
  return "unstated";
}

}  // namespace

Result<MeshFrame> readColladaFrame(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return Error{"cannot read mesh " + path};
  std::ostringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  MeshFrame frame;
  frame.format = "COLLADA";
  frame.up = UpAxis::kY;
  frame.up_by_default = true;
  // The document's own <asset> is the first one: COLLADA puts it first under the root, and the
  // <asset>s of geometries and nodes (which assimp ignores for units too) come later.
  const size_t begin = xml.find("<asset");
  const size_t end = begin == std::string::npos ? begin : xml.find("</asset>", begin);
  if (begin == std::string::npos || end == std::string::npos)
    return frame;
  const std::string asset = xml.substr(begin, end - begin);
  std::smatch m;
  if (std::regex_search(asset, m, std::regex(R"(<up_axis>\s*([^<]*?)\s*</up_axis>)"))) {
    const std::string axis = m[1];
    if (axis == "X_UP")
      frame.up = UpAxis::kX;
    else if (axis == "Y_UP")
      frame.up = UpAxis::kY;
    else if (axis == "Z_UP")
      frame.up = UpAxis::kZ;
    else
      return Error{"mesh " + path + ": <up_axis> is '" + axis + "'; expected X_UP, Y_UP or Z_UP"};
    frame.up_by_default = false;
  }
  if (std::regex_search(asset, m, std::regex(R"(<unit\b[^>]*\bmeter\s*=\s*["']([^"']*)["'])"))) {
    const std::string value = m[1];
    const double unit = parseNumber(value).value_or(0.0);
    if (!std::isfinite(unit) || !(unit > 0.0))
      return Error{"mesh " + path + ": <unit meter=\"" + value +
                   "\"> is not a positive number of metres"};
    frame.unit = unit;
    frame.unit_stated = true;
  }
  return frame;
}

std::string describe(const MeshFrame& f) {
  std::string up;
  if (f.up == UpAxis::kUnstated)
    return f.format + ", no frame in the file: taken as is (Z up, metres)";
  if (f.format == "glTF")
    up = "+Y up (the glTF spec) turned to Z up";
  else if (f.up == UpAxis::kZ)
    up = "Z_UP";
  else
    up = std::string(axisName(f.up)) + (f.up_by_default ? " (no <up_axis>: the default)" : "") +
         " turned to Z up";
  std::string unit;
  if (f.format == "glTF")
    unit = "metres (the glTF spec)";
  else if (!f.unit_stated)
    unit = "no unit (taken as metres)";
  else
    unit = "unit " + formatNumber(f.unit) + " m" + (f.unit != 1.0 ? " → scaled to metres" : "");
  // "As read" only where the file itself said Z up and metres: a default is an assumption.
  const bool as_read = f.up == UpAxis::kZ && f.unit_stated && f.unit == 1.0;
  return f.format + ", " + up + ", " + unit + (as_read ? " (as read)" : "");
}

}  // namespace defvol
