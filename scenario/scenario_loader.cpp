#include "scenario/scenario_loader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>

#include "body/material.h"
#include "core/input_file.h"
#include "core/stopwatch.h"
#include "core/units.h"
#include "geometry/mesh_import.h"
#include "scenario/planner_fields.h"
#include "scenario/yaml_fields.h"

namespace defvol {

namespace {

namespace fs = std::filesystem;
using yaml::Field;
using yaml::Fields;
using yaml::nearestWord;
using yaml::parseYaml;
using yaml::YamlError;

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Obstacles, positions and sizes lie within this of the origin [m]: beyond it Bullet's distances
/// (margins of millimetres on coordinates of 1e4 m) lose the precision the planner relies on.
constexpr double kWorldExtent = 1e4;

// ---- poses ------------------------------------------------------------------------------------

/// R = Rz(yaw) Ry(pitch) Rx(roll): roll about x first, then pitch about y, then yaw about z.
Eigen::Matrix3d rollPitchYaw(const Eigen::Vector3d& rpy_degrees) {
  const Eigen::Vector3d a = rpy_degrees * kDegree;
  return (Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// The pose keys (position, and rpy or quaternion) of a mapping.
Eigen::Isometry3d readPose(const Fields& f) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (f.has("position")) {
    pose.translation() = f.get("position").vec3();
    if (pose.translation().lpNorm<Eigen::Infinity>() > kWorldExtent)
      f.get("position")
          .fail("a coordinate is beyond 1e4 m", "a position within 10 km (1e4 m) of the origin");
  }
  if (f.has("rpy") && f.has("quaternion"))
    f.get("quaternion").fail("both 'rpy' and 'quaternion' are given", "one rotation");
  if (f.has("rpy")) {
    const Eigen::Vector3d rpy = f.get("rpy").vec3();
    if (rpy.lpNorm<Eigen::Infinity>() > 360.0)
      f.get("rpy").fail("an angle is beyond a full turn",
                        "[roll, pitch, yaw] in degrees, each within [-360, 360]");
    pose.linear() = rollPitchYaw(rpy);
  } else if (f.has("quaternion")) {
    const Field q = f.get("quaternion");
    const auto v = q.numbers(4);
    Eigen::Quaterniond quat(v[0], v[1], v[2], v[3]);
    const double norm = quat.norm();
    if (std::abs(norm - 1.0) > 1e-3) {
      q.fail("not a unit quaternion (|q| = " + formatNumber(norm) + ")",
             "[w, x, y, z] with w^2 + x^2 + y^2 + z^2 = 1");
    }
    pose.linear() = quat.normalized().toRotationMatrix();
  }
  return pose;
}

/// Three positive numbers (a size, a spacing, a scale); `expected` says which, for the message.
Eigen::Vector3d positiveTriple(const Field& field, const std::string& expected,
                               double most = kInf) {
  if (!field.isSequence() || field.node().size() != 3) {
    field.fail(field.isSequence() ? "got a list of " + std::to_string(field.node().size())
                                  : "got '" + field.node().Scalar() + "'",
               expected);
  }
  Eigen::Vector3d v;
  const auto items = field.items();
  for (int a = 0; a < 3; ++a)
    v[a] = items[a].number(0.0, most, true);
  return v;
}

// ---- object and limits ------------------------------------------------------------------------

LatticeSettings readObject(const Field& field, long long max_masses) {
  const Fields f(field, {"lattice", "size", "spacing", "material", "zeta", "model", "law"});
  LatticeSettings s;
  const Field dims = f.get("lattice");
  if (!dims.isSequence())
    dims.fail("got '" + dims.node().Scalar() + "'", "[nx, ny, nz], like [21, 3, 3]");
  const auto items = dims.items();
  if (items.size() != 3)
    dims.fail("got a list of " + std::to_string(items.size()), "[nx, ny, nz], like [21, 3, 3]");
  for (int a = 0; a < 3; ++a)
    s.dims[a] = static_cast<int>(items[a].integer(2, 10000));
  s.max_masses = max_masses;
  const long long masses = 1LL * s.dims[0] * s.dims[1] * s.dims[2];
  if (masses > max_masses)
    dims.fail(std::to_string(masses) + " masses, above the cap of " + std::to_string(max_masses),
              "fewer masses per axis, or a higher cap (caps.masses)");

  const std::string extent = f.oneOf({"size", "spacing"});
  const Eigen::Vector3d ext =
      positiveTriple(f.get(extent.c_str()), "a list of 3 numbers, like [0, 0.5, 1]");
  const std::array<double, 3> e{ext[0], ext[1], ext[2]};
  s.spacing = extent == "size" ? LatticeSettings::spacingForSize(s.dims, e) : e;
  if (Status ok = checkSpacingRange(s.spacing); !ok)
    f.get(extent.c_str()).fail(ok.error().message);

  const Field mat = f.get("material");
  const Fields m(mat, {"young", "poisson", "lambda", "mu"});
  Result<Material> material = Error{""};
  if (m.has("young") || m.has("poisson")) {
    if (m.has("lambda") || m.has("mu"))
      mat.fail("mixes (young, poisson) with (lambda, mu)", "one pair");
    const double young = m.get("young").number(0.0, kInf, true);
    const double poisson = m.get("poisson").number(-1.0, 0.5, true, true);
    material = materialFromYoungPoisson(young, poisson);
  } else {
    const double lambda = m.get("lambda").number();
    const double mu = m.get("mu").number(0.0, kInf, true);
    material = materialFromLame(lambda, mu);
  }
  if (!material)
    mat.fail(material.error().message);
  s.material = material.value();
  if (Status ok = checkStiffnessRange(s); !ok)
    mat.fail(ok.error().message);
  if (f.has("zeta"))
    s.springs.zeta = f.get("zeta").number(0.0, 1.0, false, true);
  if (f.has("model")) {
    const Field model = f.get("model");
    if (!s.setModel(model.node().Scalar()))
      model.fail("got '" + model.node().Scalar() + "'", "springs, paper or fem");
  }
  if (f.has("law")) {
    const Field law = f.get("law");
    if (!s.hasLaw())
      law.fail("a material law with the spring model", "model: fem, or no law");
    const Result<FemLaw> parsed = femLawFromString(law.node().Scalar());
    if (!parsed)
      law.fail("got '" + law.node().Scalar() + "'", "neo-hookean or stvk");
    s.fem.law = parsed.value();
  }
  return s;
}

void readLimits(const Field& field, Scenario& sc) {
  const Fields f(field, {"strain", "curvature", "clearance"});
  if (f.has("strain"))
    sc.problem.limits.strain = f.get("strain").number(0.0, 1.0, true);
  if (f.has("curvature"))
    sc.problem.limits.curvature = f.get("curvature").number(0.0, kInf, true);
  if (f.has("clearance"))
    sc.problem.clearance = f.get("clearance").number(0.0, kInf);
}

// ---- obstacles --------------------------------------------------------------------------------

Obstacle readObstacle(const Field& field, const fs::path& folder, const ResourceCaps& caps,
                      const LoadProgress& progress) {
  const Fields f(field, {"name", "mesh", "scale", "box", "sphere", "cylinder", "position", "rpy",
                         "quaternion", "colour", "opacity"});
  Obstacle o;
  o.where = field.where();
  if (f.has("name"))
    o.name = f.get("name").string();
  if (f.has("colour")) {
    const Field c = f.get("colour");
    const std::vector<double> rgb = c.numbers(3);
    for (double v : rgb) {
      if (v < 0.0 || v > 1.0)
        c.fail("a channel is outside [0, 1]", "[r, g, b], each in [0, 1]");
    }
    o.colour = Eigen::Vector3d(rgb[0], rgb[1], rgb[2]);
  }
  if (f.has("opacity"))
    o.opacity = f.get("opacity").number(0.0, 1.0, true);
  o.pose = readPose(f);
  const std::string kind = f.oneOf({"mesh", "box", "sphere", "cylinder"});
  if (kind != "mesh" && f.has("scale"))
    f.get("scale").fail("'scale' applies to meshes only", "the primitive's own size");
  if (kind == "mesh") {
    o.kind = Obstacle::Kind::kMesh;
    const Field file = f.get("mesh");
    const fs::path relative = file.string();
    const fs::path resolved = relative.is_absolute() ? relative : folder / relative;
    o.mesh_path = resolved.lexically_normal().string();
    std::error_code ec;
    if (fs::exists(resolved, ec)) {
      if (Status ok = checkInputFile(o.mesh_path, "mesh file"); !ok)
        file.fail(ok.error().message, "a mesh file: OBJ, STL, PLY, COLLADA or glTF");
    } else {
      // OMPL.app's meshes may not be redistributed, so they are not shipped: say how to get them.
      const fs::path parent = resolved.lexically_normal().parent_path();
      const std::string hint =
          parent.filename() == "ompl_app" && parent.parent_path().filename() == "assets"
              ? "; OMPL.app's meshes are not shipped (their licence forbids redistribution): "
                "copy them from your checkout of OMPL.app with tools/copy_ompl_app_meshes.sh "
                "OMPLAPP_DIR (see assets/ompl_app/README.md)"
              : "";
      file.fail("mesh file '" + relative.string() + "' not found (looked for " +
                    fs::absolute(resolved).lexically_normal().string() + ")" + hint,
                "a path relative to the scenario file");
    }
    std::error_code size_error;
    const std::uintmax_t bytes = fs::file_size(o.mesh_path, size_error);
    const bool long_load = progress && !size_error && bytes >= kLongMeshBytes;
    if (long_load)
      progress("reading mesh " + relative.string() + " (" + std::to_string(bytes >> 20) +
               " MB) ...");
    const Stopwatch watch;
    Result<ImportedMesh> mesh = loadMesh(o.mesh_path, caps.mesh_bytes);
    if (long_load && mesh)
      progress("read mesh " + relative.string() + ": " +
               std::to_string(mesh.value().mesh.F.rows()) + " triangles in " +
               std::to_string(static_cast<int>(std::lround(watch.seconds()))) + " s");
    if (!mesh)
      file.fail(mesh.error().message, "an OBJ, STL, PLY, COLLADA or glTF file with triangles");
    o.mesh = std::move(mesh.value().mesh);
    o.mesh_frame = std::move(mesh.value().frame);
    if (f.has("scale")) {
      const Field sc = f.get("scale");
      if (sc.isScalar())
        o.scale.setConstant(sc.number(0.0, kInf, true));
      else
        o.scale = positiveTriple(sc, "a number or [sx, sy, sz]");
    }
    const double reach =
        (o.mesh.V.cwiseAbs().colwise().maxCoeff().transpose().array() * o.scale.array()).maxCoeff();
    if (reach > kWorldExtent)
      (f.has("scale") ? f.get("scale") : file)
          .fail("the mesh, scaled, reaches " + formatNumber(reach) + " m from its origin",
                "a mesh within 1e4 m of its origin once scaled (set 'scale' to its unit: 0.001 "
                "for millimetres)");
  } else if (kind == "box") {
    o.kind = Obstacle::Kind::kBox;
    o.size = positiveTriple(f.get("box"), "[sx, sy, sz], the full size", 2.0 * kWorldExtent);
  } else if (kind == "sphere") {
    o.kind = Obstacle::Kind::kSphere;
    o.radius = f.get("sphere").number(0.0, kWorldExtent, true);
  } else {
    o.kind = Obstacle::Kind::kCylinder;
    const Fields c(f.get("cylinder"), {"radius", "height"});
    o.radius = c.get("radius").number(0.0, kWorldExtent, true);
    o.height = c.get("height").number(0.0, 2.0 * kWorldExtent, true);
  }
  return o;
}

/// The obstacle list, within the caps (what the collision world handles in reasonable time).
std::vector<Obstacle> readObstacles(const Field& list, const fs::path& folder,
                                    const ResourceCaps& caps, const LoadProgress& progress) {
  const std::vector<Field> items = list.items();
  if (static_cast<long>(items.size()) > caps.obstacles)
    list.fail(std::to_string(items.size()) + " obstacles, above the cap of " +
                  std::to_string(caps.obstacles),
              "fewer (merge small ones into one mesh), or a higher cap (caps.obstacles)");
  std::vector<Obstacle> obstacles;
  long triangles = 0;
  for (const Field& o : items) {
    obstacles.push_back(readObstacle(o, folder, caps, progress));
    triangles += static_cast<long>(obstacles.back().mesh.F.rows());
    if (triangles > caps.triangles)
      o.fail("the meshes so far hold " + std::to_string(triangles) +
                 " triangles, above the cap of " + std::to_string(caps.triangles),
             "fewer (decimate the mesh, e.g. with Blender's Decimate modifier or meshlab), or a "
             "higher cap (caps.triangles)");
  }
  return obstacles;
}

/// The resource caps a scenario raises (or lowers); the masses' cap goes to the object.
ResourceCaps readCaps(const Field& field, long long& max_masses) {
  const Fields f(field, {"masses", "obstacles", "triangles", "mesh_megabytes"});
  ResourceCaps caps;
  if (f.has("masses"))
    max_masses = f.get("masses").integer(8, 1'000'000'000);
  if (f.has("obstacles"))
    caps.obstacles = static_cast<long>(f.get("obstacles").integer(1, 100'000'000));
  if (f.has("triangles"))
    caps.triangles = static_cast<long>(f.get("triangles").integer(1, 1'000'000'000));
  if (f.has("mesh_megabytes"))
    caps.mesh_bytes = static_cast<std::uintmax_t>(f.get("mesh_megabytes").integer(1, 1'000'000))
                      << 20;
  return caps;
}

// ---- configurations and bounds ----------------------------------------------------------------

const char* const kConstraintKeys[5] = {"x", "y", "z", "theta", "phi"};

/// {x, y, z, theta, phi} with angles in degrees (x required, the rest default to 0), or "rest".
PipeConstraint readConstraint(const Field& field, const Lattice& lattice) {
  if (field.isScalar()) {
    if (field.string() != "rest")
      field.fail("got '" + field.string() + "'",
                 "rest, or {x: .., y: .., z: .., theta: .., phi: ..}");
    return PipeConstraint::rest(lattice);
  }
  const Fields f(field, {"x", "y", "z", "theta", "phi"});
  PipeConstraint c;
  c.x = f.get("x").number();
  if (f.has("y"))
    c.y = f.get("y").number();
  if (f.has("z"))
    c.z = f.get("z").number();
  if (f.has("theta"))
    c.theta = f.get("theta").number(-360.0, 360.0) * kDegree;
  if (f.has("phi"))
    c.phi = f.get("phi").number(-90.0, 90.0) * kDegree;
  const Status ok = c.validate(lattice);
  if (!ok)
    field.fail(ok.error().message);
  return c;
}

std::array<double, 5> constraintValues(const PipeConstraint& c) {
  return {c.x, c.y, c.z, c.theta, c.phi};
}

Configuration readConfiguration(const Field& field, const Lattice& lattice, bool anchored) {
  const Fields f(field, {"constraint", "position", "rpy", "quaternion"});
  Configuration cfg;
  cfg.constraint = readConstraint(f.get("constraint"), lattice);
  if (anchored) {
    f.forbid({"position", "rpy", "quaternion"},
             "the object is anchored (the top-level 'anchor' fixes face A); remove it, or remove "
             "'anchor' to plan a free-flying object");
  } else {
    if (!f.has("position"))
      field.fail(
          "missing key 'position' (face A's origin in the world; the object is free "
          "because the scenario has no 'anchor')");
    cfg.pose = readPose(f);
  }
  return cfg;
}

void readBounds(const Field& field, Scenario& sc) {
  const Fields f(field, {"constraint", "position"});
  const Fields c(f.get("constraint"), {"x", "y", "z", "theta", "phi"});
  // Each range lies where its value may (a position within the world, θ within a turn, φ within
  // a quarter): wider ends sample nothing valid, and [-1e308, 1e308] has an infinite width.
  const double reach[5] = {kWorldExtent, kWorldExtent, kWorldExtent, 360.0, 90.0};
  const char* const units[5] = {" m", " m", " m", " degrees", " degrees"};
  for (int d = 0; d < 5; ++d) {
    const Field range = c.get(kConstraintKeys[d]);
    const auto [lo, hi] = range.range();
    if (lo < -reach[d] || hi > reach[d])
      range.fail(
          "[" + formatNumber(lo) + ", " + formatNumber(hi) + "] reaches beyond ±" +
              formatNumber(reach[d]) + units[d],
          "a range within [" + formatNumber(-reach[d]) + ", " + formatNumber(reach[d]) + "]");
    const double unit = d >= 3 ? kDegree : 1.0;
    sc.problem.bounds.constraint_min[d] = lo * unit;
    sc.problem.bounds.constraint_max[d] = hi * unit;
  }
  if (sc.anchored()) {
    f.forbid({"position"}, "the object is anchored, so face A does not move");
    return;
  }
  const Fields p(f.get("position"), {"min", "max"});
  for (const char* end : {"min", "max"}) {
    if (p.get(end).vec3().lpNorm<Eigen::Infinity>() > kWorldExtent)
      p.get(end).fail("a coordinate is beyond 1e4 m",
                      "bounds within 10 km (1e4 m) of the origin, as every position");
  }
  sc.problem.bounds.position_min = p.get("min").vec3();
  sc.problem.bounds.position_max = p.get("max").vec3();
  for (int a = 0; a < 3; ++a) {
    if (sc.problem.bounds.position_min[a] > sc.problem.bounds.position_max[a])
      p.get("max").fail("max is below min along axis " + std::to_string(a), "min <= max");
  }
}

/// The start or goal inside the bounds, or an error at the offending value.
void checkInBounds(const Field& config_field, const Configuration& cfg, const Scenario& sc,
                   const char* which) {
  const Fields f(config_field, {"constraint", "position", "rpy", "quaternion"});
  const auto v = constraintValues(cfg.constraint);
  for (int d = 0; d < 5; ++d) {
    const double lo = sc.problem.bounds.constraint_min[d], hi = sc.problem.bounds.constraint_max[d];
    if (v[d] >= lo - 1e-12 && v[d] <= hi + 1e-12)
      continue;
    const double unit = d >= 3 ? kDegree : 1.0;
    Field at = f.get("constraint");
    if (at.isMap()) {
      const Fields c(at, {"x", "y", "z", "theta", "phi"});
      if (c.has(kConstraintKeys[d]))
        at = c.get(kConstraintKeys[d]);
    }
    at.fail(std::string("the ") + which + " is outside the bounds: " + kConstraintKeys[d] + " = " +
                formatNumber(v[d] / unit) + " is not in bounds.constraint." + kConstraintKeys[d] +
                " [" + formatNumber(lo / unit) + ", " + formatNumber(hi / unit) + "]",
            "a value inside the bounds, or wider bounds");
  }
  if (sc.anchored())
    return;
  const Eigen::Vector3d p = cfg.pose.translation();
  for (int a = 0; a < 3; ++a) {
    if (p[a] >= sc.problem.bounds.position_min[a] - 1e-12 &&
        p[a] <= sc.problem.bounds.position_max[a] + 1e-12)
      continue;
    f.get("position")
        .fail(std::string("the ") + which + " is outside the bounds: " + "xyz"[a] + " = " +
                  formatNumber(p[a]) + " is not in bounds.position [" +
                  formatNumber(sc.problem.bounds.position_min[a]) + ", " +
                  formatNumber(sc.problem.bounds.position_max[a]) + "]",
              "a position inside the bounds, or wider bounds");
  }
}

// ---- render ----------------------------------------------------------------------------------

void readRender(const Field& field, RenderOptions& r) {
  const Fields f(field, {"width", "height", "camera", "frames", "snapshots", "snapshot_style",
                         "strain_colours"});
  if (f.has("width"))
    r.width = static_cast<int>(f.get("width").integer(16, 8192));
  if (f.has("height"))
    r.height = static_cast<int>(f.get("height").integer(16, 8192));
  if (f.has("frames"))
    r.frames = static_cast<int>(f.get("frames").integer(1, 100000));
  if (f.has("snapshots"))
    r.snapshots = static_cast<int>(f.get("snapshots").integer(1, 64));
  if (f.has("snapshot_style")) {
    r.snapshot_style = f.get("snapshot_style").word({"overlay", "panels"}) == "overlay"
                           ? RenderOptions::SnapshotStyle::kOverlay
                           : RenderOptions::SnapshotStyle::kPanels;
  }
  if (f.has("strain_colours"))
    r.strain_colours = f.get("strain_colours").boolean();
  if (f.has("camera")) {
    const Field cam_field = f.get("camera");
    const Fields c(cam_field, {"eye", "target", "up", "fov"});
    Camera cam;
    cam.eye = c.get("eye").vec3();
    cam.target = c.get("target").vec3();
    if (c.has("up"))
      cam.up = c.get("up").vec3();
    if (c.has("fov"))
      cam.fov = c.get("fov").number(1.0, 170.0) * kDegree;
    if (cam.target.lpNorm<Eigen::Infinity>() > kWorldExtent)
      c.get("target").fail("a coordinate is beyond 1e4 m",
                           "a target within 10 km (1e4 m) of the origin, as every position");
    const Eigen::Vector3d view = cam.target - cam.eye;
    // Beyond this the scene is a speck, and the view direction's square overflows (1e300 m).
    constexpr double kMaxEyeDistance = 10.0 * kWorldExtent;
    if (!(view.lpNorm<Eigen::Infinity>() <= kMaxEyeDistance) || view.norm() > kMaxEyeDistance)
      c.get("eye").fail(
          "the eye is " + formatNumber(view.stableNorm()) + " m from the target, beyond 1e5 m",
          "an eye within 100 km (1e5 m) of the target");
    if (view.norm() < 1e-9)
      c.get("target").fail("the camera's target is its eye", "a target away from the eye");
    if (cam.up.norm() < 1e-9 || view.normalized().cross(cam.up.normalized()).norm() < 1e-6)
      c.get("up").fail("'up' is zero or along the view direction", "a direction across the view");
    r.camera = cam;
  }
}

// ---- shapes scenarios -------------------------------------------------------------------------

/// The masses of a named face: x- is face A (i = 0), x+ face B (i = nx − 1), and so on.
std::vector<int> faceMasses(const Lattice& lattice, const std::string& face) {
  const int axis = face[0] - 'x';
  const int n = lattice.settings().dims[axis];
  const int layer = face[1] == '-' ? 0 : n - 1;
  std::vector<int> out;
  for (int i = 0; i < lattice.nx(); ++i)
    for (int j = 0; j < lattice.ny(); ++j)
      for (int k = 0; k < lattice.nz(); ++k) {
        const int c[3] = {i, j, k};
        if (c[axis] == layer)
          out.push_back(lattice.index(i, j, k));
      }
  return out;
}

ShapeCase readShape(const Field& field, const Lattice& lattice, int number) {
  const Fields f(field, {"name", "constraint", "hold", "poke"});
  ShapeCase sc;
  sc.where = field.where();
  sc.name = f.has("name") ? f.get("name").string() : "shape " + std::to_string(number + 1);
  const std::string kind = f.oneOf({"constraint", "hold"});
  if (kind == "constraint") {
    f.forbid({"poke"}, "a pipe constraint fixes both end faces; use 'hold' to poke a face");
    sc.pipe = readConstraint(f.get("constraint"), lattice);
    sc.fixed = sc.pipe->fixedMasses(lattice);
    return sc;
  }
  std::vector<bool> held(lattice.massCount(), false);
  for (const Field& face : f.get("hold").items()) {
    for (int m : faceMasses(lattice, face.word({"x-", "x+", "y-", "y+", "z-", "z+"}))) {
      if (held[m])
        continue;
      held[m] = true;
      sc.fixed.indices.push_back(m);
    }
  }
  if (sc.fixed.indices.empty())
    f.get("hold").fail("no face is held", "a list of faces, like [x-, x+]");
  Positions targets(static_cast<Eigen::Index>(sc.fixed.indices.size()) + (f.has("poke") ? 1 : 0),
                    3);
  for (size_t r = 0; r < sc.fixed.indices.size(); ++r)
    targets.row(static_cast<Eigen::Index>(r)) = lattice.rest().row(sc.fixed.indices[r]);
  if (f.has("poke")) {
    const Fields p(f.get("poke"), {"mass", "offset"});
    const Field mass = p.get("mass");
    const auto ijk = mass.items();
    if (ijk.size() != 3)
      mass.fail("got a list of " + std::to_string(ijk.size()), "a lattice index [i, j, k]");
    int c[3];
    for (int a = 0; a < 3; ++a)
      c[a] = static_cast<int>(ijk[a].integer(0, lattice.settings().dims[a] - 1));
    const int m = lattice.index(c[0], c[1], c[2]);
    if (held[m])
      mass.fail("the poked mass is on a held face", "a mass on a free face");
    const Eigen::Vector3d offset = p.get("offset").vec3();
    sc.fixed.indices.push_back(m);
    targets.row(targets.rows() - 1) = lattice.rest().row(m) + offset.transpose();
  }
  sc.fixed.targets = targets;
  const Status ok = sc.fixed.validate(lattice);
  if (!ok)
    field.fail(ok.error().message);
  return sc;
}

// ---- the whole file ---------------------------------------------------------------------------

/// The scenario's name names its output folder (out/NAME), so it must be one plain folder name:
/// "../x" or "/etc" would write outside out/.
std::string readName(const Field& field) {
  const std::string name = field.string();
  constexpr size_t kLongest = 100;
  const bool plain = !name.empty() && name.size() <= kLongest && name != "." && name != ".." &&
                     std::all_of(name.begin(), name.end(), [](unsigned char c) {
                       return std::isalnum(c) || c == '_' || c == '-' || c == '.' || c == ' ';
                     });
  if (!plain)
    field.fail("got '" + name + "', which is not one plain folder name",
               "letters, digits, '_', '-', '.' and spaces, at most 100 characters, not '.' or "
               "'..' (it names the output folder out/NAME)");
  return name;
}

Scenario readScenario(const Field& root, const std::string& path, const LoadProgress& progress) {
  if (!root.node().IsDefined() || root.node().IsNull())
    root.fail("the file is empty", "a scenario mapping (see scenarios/README.md)");
  const Fields f(root, {"name", "description", "kind", "caps", "object", "limits", "anchor",
                        "obstacles", "start", "goal", "bounds", "planner", "shapes", "render"});
  Scenario sc;
  sc.path = path;
  sc.name = f.has("name") ? readName(f.get("name")) : fs::path(path).stem().string();
  if (f.has("description"))
    f.get("description").string();
  if (f.has("kind"))
    sc.kind = f.get("kind").word({"plan", "shapes"}) == "plan" ? Scenario::Kind::kPlan
                                                               : Scenario::Kind::kShapes;

  long long max_masses = kDefaultMaxMasses;
  if (f.has("caps"))
    sc.caps = readCaps(f.get("caps"), max_masses);
  sc.problem.object = readObject(f.get("object"), max_masses);
  Result<Lattice> lattice = Lattice::create(sc.problem.object);
  if (!lattice)
    f.get("object").fail(lattice.error().message);
  if (f.has("limits"))
    readLimits(f.get("limits"), sc);

  const fs::path folder = fs::path(path).parent_path();
  if (f.has("obstacles"))
    sc.obstacles = readObstacles(f.get("obstacles"), folder, sc.caps, progress);
  if (f.has("render"))
    readRender(f.get("render"), sc.render);

  if (sc.kind == Scenario::Kind::kShapes) {
    f.forbid({"anchor", "start", "goal", "bounds", "planner"},
             "this is a 'kind: shapes' scenario, which lists shapes under 'shapes'");
    const auto shapes = f.get("shapes").items();
    if (shapes.empty())
      f.get("shapes").fail("the list is empty", "at least one shape");
    for (size_t i = 0; i < shapes.size(); ++i)
      sc.shapes.push_back(readShape(shapes[i], lattice.value(), static_cast<int>(i)));
    return sc;
  }

  f.forbid({"shapes"}, "'shapes' belongs to 'kind: shapes' scenarios; this one plans");
  if (f.has("anchor")) {
    const Fields a(f.get("anchor"), {"position", "rpy", "quaternion"});
    sc.problem.anchor = readPose(a);
  }
  const Field start = f.get("start"), goal = f.get("goal");
  sc.problem.start = readConfiguration(start, lattice.value(), sc.anchored());
  sc.problem.goal = readConfiguration(goal, lattice.value(), sc.anchored());
  sc.start_where = start.where();
  sc.goal_where = goal.where();
  if (sc.anchored())
    sc.problem.start.pose = sc.problem.goal.pose = *sc.problem.anchor;
  readBounds(f.get("bounds"), sc);
  checkInBounds(start, sc.problem.start, sc, "start");
  checkInBounds(goal, sc.problem.goal, sc, "goal");
  if (f.has("planner"))
    yaml::readPlanner(f.get("planner"), sc.planner);
  return sc;
}

}  // namespace

Result<Scenario> parseScenario(const std::string& text, const std::string& path,
                               const LoadProgress& progress) {
  try {
    const Field root = parseYaml(text, &path);
    return readScenario(root, path, progress);
  } catch (const YamlError& e) {
    return Error{e.what()};
  } catch (const YAML::Exception& e) {
    // yaml-cpp's own conversions should all be guarded above; this keeps a missed one an error.
    return Error{path + ":" + std::to_string(e.mark.line + 1) + ":" +
                 std::to_string(e.mark.column + 1) + ": " + e.msg};
  }
}

Result<Scenario> loadScenario(const std::string& path, const LoadProgress& progress) {
  Result<std::string> text = readInputFile(path, "scenario file", kMaxScenarioBytes);
  if (!text)
    return text.error();
  return parseScenario(text.value(), path, progress);
}

}  // namespace defvol
