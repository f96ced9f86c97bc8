#include "geometry/gjk.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace defvol {

namespace {

using Eigen::Vector3d;

constexpr double kInf = std::numeric_limits<double>::infinity();
// Relative gap between the bounds below which |v| counts as the distance.
constexpr double kRelGap = 1e-10;

struct Simplex {
  std::array<Vector3d, 4> p;
  int n = 0;
};

// Copies only the points in use: the rest are uninitialized.
void copySimplex(const Simplex& from, Simplex& to) {
  for (int i = 0; i < from.n; ++i) {
    to.p[i] = from.p[i];
  }
  to.n = from.n;
}

Vector3d support(PointSet a, PointSet b, const Vector3d& d) {
  int ia = 0, ib = 0;
  double best_a = a.points[0].dot(d), best_b = b.points[0].dot(d);
  for (int i = 1; i < a.n; ++i) {
    const double da = a.points[i].dot(d);
    if (da > best_a) {
      best_a = da;
      ia = i;
    }
  }
  for (int i = 1; i < b.n; ++i) {
    const double db = b.points[i].dot(d);
    if (db < best_b) {
      best_b = db;
      ib = i;
    }
  }
  return a.points[ia] - b.points[ib];
}

Vector3d closestOnSegment(const Vector3d& a, const Vector3d& b, Simplex& out) {
  const Vector3d ab = b - a;
  const double t = -a.dot(ab);
  // t <= 0 also covers a zero-length segment, so the division below never sees len2 == 0.
  if (t <= 0.0) {
    out.p[0] = a, out.n = 1;
    return a;
  }
  const double len2 = ab.squaredNorm();
  if (t >= len2) {
    out.p[0] = b, out.n = 1;
    return b;
  }
  out.p[0] = a, out.p[1] = b, out.n = 2;
  return a + (t / len2) * ab;
}

Vector3d closestOnTriangle(const Vector3d& a, const Vector3d& b, const Vector3d& c, Simplex& out) {
  const Vector3d ab = b - a, ac = c - a;
  const Vector3d n = ab.cross(ac);
  const double area2 = n.squaredNorm();
  // A sliver triangle's barycentrics are noise; its hull is then (nearly) the union of its edges.
  if (area2 > 1e-20 * ab.squaredNorm() * ac.squaredNorm()) {
    // Barycentrics of the origin's projection, taken relative to a for accuracy: the component of
    // the origin along n drops out of both triple products.
    const double wb = -n.dot(a.cross(ac)) / area2;
    const double wc = -n.dot(ab.cross(a)) / area2;
    if (wb > 0.0 && wc > 0.0 && wb + wc < 1.0) {
      out.p[0] = a, out.p[1] = b, out.p[2] = c, out.n = 3;
      return a + wb * ab + wc * ac;
    }
  }
  // Outside the face (or flat): the closest point is on an edge.
  const Vector3d* pts[3][2] = {{&a, &b}, {&b, &c}, {&a, &c}};
  Vector3d best = Vector3d::Zero();
  double best2 = kInf;
  for (const auto& e : pts) {
    Simplex s;
    const Vector3d v = closestOnSegment(*e[0], *e[1], s);
    const double v2 = v.squaredNorm();
    if (v2 < best2) {
      best2 = v2;
      best = v;
      copySimplex(s, out);
    }
  }
  return best;
}

// Sets inside when the origin is in the (non-flat) tetrahedron; otherwise the closest point lies
// on a face, and taking the best of all four faces needs no visibility test: no face point is
// closer than the true closest point.
Vector3d closestOnTetrahedron(const Simplex& s, Simplex& out, bool& inside) {
  const Vector3d &a = s.p[0], &b = s.p[1], &c = s.p[2], &d = s.p[3];
  const Vector3d ab = b - a, ac = c - a, ad = d - a;
  const double vol = ab.dot(ac.cross(ad));
  inside = false;
  if (std::abs(vol) > 1e-10 * ab.norm() * ac.norm() * ad.norm()) {
    // Signed volumes with one vertex replaced by the origin: barycentrics times vol.
    const double va = b.dot(c.cross(d));
    const double vb = -a.dot(ac.cross(ad));
    const double vc = ab.dot(-a.cross(ad));
    const double vd = ab.dot(ac.cross(-a));
    if (va * vol >= 0.0 && vb * vol >= 0.0 && vc * vol >= 0.0 && vd * vol >= 0.0) {
      inside = true;
      copySimplex(s, out);
      return Vector3d::Zero();
    }
  }
  const int faces[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  Vector3d best = Vector3d::Zero();
  double best2 = kInf;
  for (const auto& f : faces) {
    Simplex t;
    const Vector3d v = closestOnTriangle(s.p[f[0]], s.p[f[1]], s.p[f[2]], t);
    const double v2 = v.squaredNorm();
    if (v2 < best2) {
      best2 = v2;
      best = v;
      copySimplex(t, out);
    }
  }
  return best;
}

bool inSimplex(const Simplex& s, const Vector3d& w) {
  for (int i = 0; i < s.n; ++i)
    if (s.p[i] == w)
      return true;
  return false;
}

/// Reduces s to the face carrying its closest point to the origin and returns that point.
Vector3d closestOnSimplex(Simplex& s, bool& inside) {
  inside = false;
  Simplex out;
  Vector3d v;
  switch (s.n) {
    case 1:
      return s.p[0];
    case 2:
      v = closestOnSegment(s.p[0], s.p[1], out);
      break;
    case 3:
      v = closestOnTriangle(s.p[0], s.p[1], s.p[2], out);
      break;
    default:
      v = closestOnTetrahedron(s, out, inside);
      break;
  }
  copySimplex(out, s);
  return v;
}

}  // namespace

bool hullsWithin(const CellHull& a_hull, const CellHull& b_hull, double tol) {
  // The difference of two 8-point sets has at most 64 vertices, and GJK never revisits a simplex.
  constexpr int kMaxIterations = 64;
  const PointSet a{a_hull.data(), 8}, b{b_hull.data(), 8};
  const double tol2 = tol * tol;
  Simplex s;
  s.p[0] = a.points[0] - b.points[0];
  s.n = 1;
  Vector3d v = s.p[0];
  for (int it = 0; it < kMaxIterations; ++it) {
    const double vv = v.squaredNorm();
    if (vv <= tol2) {
      return true;
    }
    const Vector3d w = support(a, b, -v);
    const double vw = v.dot(w);
    // v·w/|v| bounds the distance from below: once past tol, the hulls are apart.
    if (vw > 0.0 && vw * vw > tol2 * vv) {
      return false;
    }
    // The lower bound is at most tol and the upper one meets it: the distance is within tol.
    if (vv - vw <= kRelGap * vv) {
      return true;
    }
    // A repeated support point would not shrink the simplex: stuck between the bounds.
    if (inSimplex(s, w)) {
      return true;
    }
    s.p[s.n++] = w;
    bool inside = false;
    const Vector3d next = closestOnSimplex(s, inside);
    if (inside) {
      return true;
    }
    // In exact arithmetic |v| strictly decreases; a stall is rounding, and undecided.
    if (!(next.squaredNorm() < vv)) {
      return true;
    }
    v = next;
  }
  return true;
}

double hullDistance(PointSet a, PointSet b, bool* overlap) {
  // The difference has at most a.n × b.n vertices, and GJK never revisits a simplex.
  const int max_iterations = a.n * b.n + 4;
  *overlap = false;
  Simplex s;
  s.p[0] = a.points[0] - b.points[0];
  s.n = 1;
  Vector3d v = s.p[0];
  for (int it = 0; it < max_iterations; ++it) {
    const double vv = v.squaredNorm();
    if (vv == 0.0)
      break;
    const Vector3d w = support(a, b, -v);
    // Converged: the lower bound v·w/|v| meets the upper one |v|, or a support point repeats,
    // or rounding stalls the descent; |v| stays an upper bound throughout.
    if (vv - v.dot(w) <= kRelGap * vv || inSimplex(s, w))
      return std::sqrt(vv);
    s.p[s.n++] = w;
    bool inside = false;
    const Vector3d next = closestOnSimplex(s, inside);
    if (inside)
      break;
    if (!(next.squaredNorm() < vv))
      return std::sqrt(vv);
    v = next;
  }
  if (v.squaredNorm() > 0.0 && s.n < 4)  // the iteration cap: |v| is still an upper bound
    return v.norm();
  *overlap = true;
  return 0.0;
}

}  // namespace defvol
