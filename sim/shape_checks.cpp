#include "sim/shape_checks.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace defvol {

namespace {

using Eigen::Vector3d;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string str(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

Status validateLimit(const char* name, const char* meaning, double value) {
  if (std::isfinite(value) && value > 0.0) {
    return Ok{};
  }
  return Error{std::string("shape limit '") + name + "' (" + meaning +
               ") must be a finite positive number, got " + str(value)};
}

Vector3d row(const Positions& X, int p) {
  return X.row(p).transpose();
}

// ---------------------------------------------------------------------------------------------
// Narrow phase: GJK on two 8-point convex hulls, as a boolean "distance <= tol".
//
// The simplex lives in the Minkowski difference A − B; v is the point of the current simplex
// closest to the origin, so |v| is an upper bound on the distance and, with w the support point of
// A − B in −v, v·w / |v| is a lower bound (no point of A − B lies beyond that plane). The loop
// stops as soon as one bound decides the question, which for clearly separated or clearly
// overlapping cells takes one or two iterations. The closest-point subroutines only ever return
// convex combinations of simplex points, so |v| stays a true upper bound even on degenerate
// simplices.

using Hull = std::array<Vector3d, 8>;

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

Vector3d support(const Hull& a, const Hull& b, const Vector3d& d) {
  int ia = 0, ib = 0;
  double best_a = a[0].dot(d), best_b = b[0].dot(d);
  for (int i = 1; i < 8; ++i) {
    const double da = a[i].dot(d), db = b[i].dot(d);
    if (da > best_a) {
      best_a = da;
      ia = i;
    }
    if (db < best_b) {
      best_b = db;
      ib = i;
    }
  }
  return a[ia] - b[ib];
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

/// True when the hulls are within tol of each other. Undecided cases (iteration cap, no progress
/// from rounding) count as contact: a false contact only rejects a sample, a missed one lets an
/// interpenetrating shape through.
bool hullsWithin(const Hull& a, const Hull& b, double tol) {
  // The difference of two 8-point sets has at most 64 vertices, and GJK never revisits a simplex.
  constexpr int kMaxIterations = 64;
  // Relative gap between the bounds below which |v| counts as the distance.
  constexpr double kRelGap = 1e-10;
  const double tol2 = tol * tol;
  Simplex s;
  s.p[0] = a[0] - b[0];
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
    for (int i = 0; i < s.n; ++i) {
      if (s.p[i] == w) {
        return true;
      }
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

}  // namespace

Status ShapeLimits::validate() const {
  if (auto s = validateLimit("strain", "max |l - l0|/l0 over straight springs, e.g. 0.1", strain);
      !s) {
    return s;
  }
  return validateLimit("curvature", "max |cos theta|/(l_a + l_b) over angular springs, in 1/m",
                       curvature);
}

int cellCount(const Lattice& lattice) {
  return (lattice.nx() - 1) * (lattice.ny() - 1) * (lattice.nz() - 1);
}

double maxStrain(const Lattice& lattice, const Positions& X) {
  assert(X.rows() == lattice.massCount());
  double m = 0.0;
  for (const auto& s : lattice.straightSprings()) {
    const double l = (X.row(s.q) - X.row(s.p)).norm();
    const double e = std::abs(l - s.rest) / s.rest;
    // std::max would drop a NaN; a shape with non-finite positions must fail every limit.
    if (!std::isfinite(e)) {
      return kInf;
    }
    m = std::max(m, e);
  }
  return m;
}

double maxCurvature(const Lattice& lattice, const Positions& X) {
  assert(X.rows() == lattice.massCount());
  const auto& l = lattice.spacing();
  double m = 0.0;
  for (const auto& s : lattice.angularSprings()) {
    const Vector3d u = X.row(s.a) - X.row(s.p);
    const Vector3d v = X.row(s.b) - X.row(s.p);
    const double nuv = u.norm() * v.norm();
    // A collapsed spring has no angle and infinite energy: unbounded curvature.
    if (!(nuv > 0.0) || !std::isfinite(nuv)) {
      return kInf;
    }
    const double c = std::min(1.0, std::abs(u.dot(v)) / nuv);
    if (!std::isfinite(c)) {
      return kInf;
    }
    m = std::max(m, c / (l[s.axis_a] + l[s.axis_b]));
  }
  return m;
}

std::vector<int> invertedCells(const Lattice& lattice, const Positions& X) {
  assert(X.rows() == lattice.massCount());
  const int cx = lattice.nx() - 1, cy = lattice.ny() - 1, cz = lattice.nz() - 1;
  std::vector<int> out;
  std::array<Vector3d, 8> c;  // corner (di, dj, dk) at c[di*4 + dj*2 + dk]
  int cell = 0;
  for (int i = 0; i < cx; ++i) {
    for (int j = 0; j < cy; ++j) {
      for (int k = 0; k < cz; ++k, ++cell) {
        for (int n = 0; n < 8; ++n) {
          c[n] = row(X, lattice.index(i + (n >> 2), j + ((n >> 1) & 1), k + (n & 1)));
        }
        bool inverted = false;
        for (int n = 0; n < 8 && !inverted; ++n) {
          // Each edge points the way its rest axis does, whichever side of the cell the corner
          // is on, so every corner's triple has the rest determinant lx ly lz > 0.
          const Vector3d ex = ((n & 4) ? -1.0 : 1.0) * (c[n ^ 4] - c[n]);
          const Vector3d ey = ((n & 2) ? -1.0 : 1.0) * (c[n ^ 2] - c[n]);
          const Vector3d ez = ((n & 1) ? -1.0 : 1.0) * (c[n ^ 1] - c[n]);
          // Written as !(det > 0) so that a NaN corner counts as inverted.
          inverted = !(ex.dot(ey.cross(ez)) > 0.0);
        }
        if (inverted) {
          out.push_back(cell);
        }
      }
    }
  }
  return out;  // already in increasing cell order
}

std::vector<std::pair<int, int>> selfIntersections(const Lattice& lattice, const Positions& X,
                                                   int max_pairs) {
  assert(X.rows() == lattice.massCount());
  const int cx = lattice.nx() - 1, cy = lattice.ny() - 1, cz = lattice.nz() - 1;
  const auto& sp = lattice.spacing();
  const double tol = 1e-9 * std::min({sp[0], sp[1], sp[2]});

  struct Box {
    Vector3d lo, hi;
    std::array<int, 3> ijk;
    std::array<int, 8> corners;
    int cell;
  };
  std::vector<Box> boxes;
  boxes.reserve(cellCount(lattice));
  int cell = 0;
  for (int i = 0; i < cx; ++i) {
    for (int j = 0; j < cy; ++j) {
      for (int k = 0; k < cz; ++k, ++cell) {
        Box b;
        b.ijk = {i, j, k};
        b.cell = cell;
        b.lo.setConstant(kInf);
        b.hi.setConstant(-kInf);
        bool finite = true;
        for (int c = 0; c < 8; ++c) {
          const int m = lattice.index(i + (c >> 2), j + ((c >> 1) & 1), k + (c & 1));
          b.corners[c] = m;
          const Vector3d p = row(X, m);
          finite = finite && p.allFinite();
          b.lo = b.lo.cwiseMin(p);
          b.hi = b.hi.cwiseMax(p);
        }
        // Non-finite corners would break the sort's ordering; invertedCells already flags them.
        if (finite) {
          boxes.push_back(b);
        }
      }
    }
  }

  // Sort and sweep along x. Sorting indices keeps the swaps cheap; ties are broken by cell index
  // so the visiting order is deterministic.
  const int n = static_cast<int>(boxes.size());
  std::vector<int> order(n);
  for (int s = 0; s < n; ++s) {
    order[s] = s;
  }
  std::sort(order.begin(), order.end(), [&boxes](int a, int b) {
    return boxes[a].lo.x() < boxes[b].lo.x() || (boxes[a].lo.x() == boxes[b].lo.x() && a < b);
  });

  std::vector<std::pair<int, int>> pairs;
  Hull ha, hb;
  for (int s = 0; s < n; ++s) {
    const Box& a = boxes[order[s]];
    for (int t = s + 1; t < n && boxes[order[t]].lo.x() <= a.hi.x() + tol; ++t) {
      const Box& b = boxes[order[t]];
      if (b.lo.y() > a.hi.y() + tol || a.lo.y() > b.hi.y() + tol) {
        continue;
      }
      if (b.lo.z() > a.hi.z() + tol || a.lo.z() > b.hi.z() + tol) {
        continue;
      }
      // Cells whose index ranges overlap on every axis share a lattice point.
      bool share = true;
      for (int ax = 0; ax < 3; ++ax) {
        share = share && std::abs(a.ijk[ax] - b.ijk[ax]) <= 1;
      }
      if (share) {
        continue;
      }
      for (int c = 0; c < 8; ++c) {
        ha[c] = row(X, a.corners[c]);
        hb[c] = row(X, b.corners[c]);
      }
      if (!hullsWithin(ha, hb, tol)) {
        continue;
      }
      pairs.emplace_back(std::min(a.cell, b.cell), std::max(a.cell, b.cell));
      if (max_pairs > 0 && static_cast<int>(pairs.size()) >= max_pairs) {
        std::sort(pairs.begin(), pairs.end());
        return pairs;
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

ShapeReport checkShape(const Lattice& lattice, const Positions& X) {
  ShapeReport r;
  r.strain_max = maxStrain(lattice, X);
  r.curvature_max = maxCurvature(lattice, X);
  r.inverted_cells = static_cast<int>(invertedCells(lattice, X).size());
  r.self_intersecting = !selfIntersections(lattice, X, 1).empty();
  return r;
}

}  // namespace defvol
