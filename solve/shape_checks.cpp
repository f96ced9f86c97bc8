#include "solve/shape_checks.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "body/elastic_model.h"
#include "geometry/gjk.h"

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

/// A cell's bounding box in the broad phase, with what the narrow phase needs of it.
struct CellBox {
  Vector3d lo, hi;
  std::array<int, 3> ijk;
  std::array<int, 8> corners;  ///< mass indices
  int cell;
};

/// Every cell's box, in cell order; cells with a non-finite corner are left out (they would
/// break the sort's ordering; invertedCells already flags them).
std::vector<CellBox> cellBoxes(const Lattice& lattice, const Positions& X) {
  const int cx = lattice.nx() - 1, cy = lattice.ny() - 1, cz = lattice.nz() - 1;
  std::vector<CellBox> boxes;
  boxes.reserve(cellCount(lattice));
  int cell = 0;
  for (int i = 0; i < cx; ++i) {
    for (int j = 0; j < cy; ++j) {
      for (int k = 0; k < cz; ++k, ++cell) {
        CellBox b;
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
        if (finite) {
          boxes.push_back(b);
        }
      }
    }
  }
  return boxes;
}

/// Two cells that share no mass (their index ranges are more than one apart on some axis) and
/// whose hulls are within tol.
bool cellsTouch(const CellBox& a, const CellBox& b, const Positions& X, double tol) {
  if (b.lo.y() > a.hi.y() + tol || a.lo.y() > b.hi.y() + tol) {
    return false;
  }
  if (b.lo.z() > a.hi.z() + tol || a.lo.z() > b.hi.z() + tol) {
    return false;
  }
  // Cells whose index ranges overlap on every axis share a lattice point.
  bool share = true;
  for (int ax = 0; ax < 3; ++ax) {
    share = share && std::abs(a.ijk[ax] - b.ijk[ax]) <= 1;
  }
  if (share) {
    return false;
  }
  CellHull ha, hb;
  for (int c = 0; c < 8; ++c) {
    ha[c] = row(X, a.corners[c]);
    hb[c] = row(X, b.corners[c]);
  }
  return hullsWithin(ha, hb, tol);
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
  return lattice.elastic().maxStrain(X);
}

Eigen::VectorXd massStrain(const Lattice& lattice, const Positions& X) {
  assert(X.rows() == lattice.massCount());
  return lattice.elastic().massStrain(X);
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
  const auto& sp = lattice.spacing();
  const double tol = 1e-9 * std::min({sp[0], sp[1], sp[2]});
  const std::vector<CellBox> boxes = cellBoxes(lattice, X);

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
  for (int s = 0; s < n; ++s) {
    const CellBox& a = boxes[order[s]];
    for (int t = s + 1; t < n && boxes[order[t]].lo.x() <= a.hi.x() + tol; ++t) {
      const CellBox& b = boxes[order[t]];
      if (!cellsTouch(a, b, X, tol)) {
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
