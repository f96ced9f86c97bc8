#include "body/fem_mesh.h"

#include <cassert>
#include <cmath>
#include <map>

namespace defvol {

const char* toString(FemElementKind kind) {
  return kind == FemElementKind::kQuadratic ? "quadratic" : "trilinear";
}

std::vector<std::array<int, 2>> femBlocks(int masses_along_axis, FemElementKind kind) {
  const int cells = masses_along_axis - 1;
  assert(cells >= 1);
  if (kind == FemElementKind::kTrilinear) {
    std::vector<std::array<int, 2>> out;
    for (int c = 0; c < cells; ++c)
      out.push_back({c, 1});
    return out;
  }
  if (cells == 1)
    return {{0, 1}};
  // Pairs, and where the count is odd triples in the middle, so the partition is symmetric end
  // for end (a pipe held the same way at both faces gets the same shape either way round): one
  // triple among an even number of pairs, three among an odd one. Five cells (a pair and a
  // triple) are the one count that cannot be symmetric.
  const int triples = cells % 2 == 0 ? 0 : ((cells - 3) / 2 % 2 == 0 || cells < 9 ? 1 : 3);
  const int pairs = (cells - 3 * triples) / 2;
  std::vector<int> sizes(pairs / 2, 2);
  sizes.insert(sizes.end(), triples, 3);
  sizes.insert(sizes.end(), pairs - pairs / 2, 2);
  std::vector<std::array<int, 2>> out;
  int first = 0;
  for (int n : sizes) {
    out.push_back({first, n});
    first += n;
  }
  return out;
}

namespace {

// Gauss–Legendre points and weights on [−1, 1], n = 2, 3 or 4.
void gaussLegendre(int n, std::vector<double>& t, std::vector<double>& w) {
  switch (n) {
    case 2:
      t = {-1.0 / std::sqrt(3.0), 1.0 / std::sqrt(3.0)};
      w = {1.0, 1.0};
      return;
    case 3:
      t = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
      w = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
      return;
    default: {
      assert(n == 4);
      const double a = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(1.2));
      const double b = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(1.2));
      const double wa = (18.0 + std::sqrt(30.0)) / 36.0, wb = (18.0 - std::sqrt(30.0)) / 36.0;
      t = {-b, -a, a, b};
      w = {wb, wa, wa, wb};
      return;
    }
  }
}

// The Lagrange basis on nodes m·h, m = 0..p, and its derivative, at x.
void lagrange(int p, double h, double x, double* N, double* dN) {
  for (int m = 0; m <= p; ++m) {
    double value = 1.0, slope = 0.0;
    for (int n = 0; n <= p; ++n) {
      if (n == m)
        continue;
      const double scale = 1.0 / ((m - n) * h);
      slope = slope * (x - n * h) * scale + value * scale;
      value *= (x - n * h) * scale;
    }
    N[m] = value;
    dN[m] = slope;
  }
}

// The gradients of every shape function at one rest point of the block (local coordinates).
void gradientsAt(const std::array<int, 3>& order, const std::array<double, 3>& h,
                 const std::array<double, 3>& x, double* out) {
  double N[3][4], dN[3][4];
  for (int d = 0; d < 3; ++d)
    lagrange(order[d], h[d], x[d], N[d], dN[d]);
  int a = 0;
  for (int i = 0; i <= order[0]; ++i)
    for (int j = 0; j <= order[1]; ++j)
      for (int k = 0; k <= order[2]; ++k, ++a) {
        out[3 * a + 0] = dN[0][i] * N[1][j] * N[2][k];
        out[3 * a + 1] = N[0][i] * dN[1][j] * N[2][k];
        out[3 * a + 2] = N[0][i] * N[1][j] * dN[2][k];
      }
}

FemElementType makeType(const std::array<int, 3>& order, const std::array<double, 3>& h) {
  FemElementType t;
  t.order = order;
  t.node_count = (order[0] + 1) * (order[1] + 1) * (order[2] + 1);
  // Gauss–Legendre with order + 1 points across the section (full) and order points along the
  // pipe where the order is 2 or 3: the classical reduced integration along a beam's axis, which
  // takes out the element's residual bending stiffness (fidelity bar: within 0.1 % of CalculiX
  // against 1.6 % with full integration) and a third of its cost, and which leaves no spurious
  // zero-energy mode (tests/test_fem.cpp: six rigid modes, no more, on every shape tried, single
  // elements included). Reducing across the section does leave such modes.
  std::vector<double> pt[3], pw[3];
  for (int d = 0; d < 3; ++d)
    gaussLegendre(d == 0 && order[d] >= 2 ? order[d] : order[d] + 1, pt[d], pw[d]);
  t.point_count = static_cast<int>(pt[0].size() * pt[1].size() * pt[2].size());
  t.grad.resize(3 * t.point_count * t.node_count);
  for (size_t a = 0; a < pt[0].size(); ++a)
    for (size_t b = 0; b < pt[1].size(); ++b)
      for (size_t c = 0; c < pt[2].size(); ++c) {
        std::array<double, 3> x{}, half{};
        const size_t ab[3] = {a, b, c};
        double w = 1.0;
        for (int d = 0; d < 3; ++d) {
          half[d] = 0.5 * order[d] * h[d];
          x[d] = half[d] * (pt[d][ab[d]] + 1.0);
          w *= pw[d][ab[d]] * half[d];
        }
        const int q = static_cast<int>(t.weight.size());
        t.weight.push_back(w);
        gradientsAt(order, h, x, t.grad.data() + 3 * q * t.node_count);
      }
  t.gram.assign(t.node_count * t.node_count, 0.0);
  for (int q = 0; q < t.point_count; ++q) {
    const double* g = t.grad.data() + 3 * q * t.node_count;
    for (int b = 0; b < t.node_count; ++b)
      for (int a = 0; a < t.node_count; ++a)
        t.gram[b * t.node_count + a] +=
            t.weight[q] *
            (g[3 * a] * g[3 * b] + g[3 * a + 1] * g[3 * b + 1] + g[3 * a + 2] * g[3 * b + 2]);
  }
  t.node_grad.resize(3 * t.node_count * t.node_count);
  int b = 0;
  for (int i = 0; i <= order[0]; ++i)
    for (int j = 0; j <= order[1]; ++j)
      for (int k = 0; k <= order[2]; ++k, ++b)
        gradientsAt(order, h, {i * h[0], j * h[1], k * h[2]},
                    t.node_grad.data() + 3 * b * t.node_count);
  return t;
}

}  // namespace

FemMesh FemMesh::build(const std::array<int, 3>& dims, const std::array<double, 3>& spacing,
                       FemElementKind kind) {
  FemMesh mesh;
  std::map<std::array<int, 3>, int> type_of_order;
  const auto bx = femBlocks(dims[0], kind), by = femBlocks(dims[1], kind),
             bz = femBlocks(dims[2], kind);
  mesh.node_offset.push_back(0);
  for (const auto& x : bx)
    for (const auto& y : by)
      for (const auto& z : bz) {
        const std::array<int, 3> order{x[1], y[1], z[1]};
        auto [it, added] = type_of_order.emplace(order, static_cast<int>(mesh.types.size()));
        if (added)
          mesh.types.push_back(makeType(order, spacing));
        mesh.element_type.push_back(it->second);
        for (int i = 0; i <= order[0]; ++i)
          for (int j = 0; j <= order[1]; ++j)
            for (int k = 0; k <= order[2]; ++k)
              mesh.nodes.push_back(((x[0] + i) * dims[1] + y[0] + j) * dims[2] + z[0] + k);
        mesh.node_offset.push_back(static_cast<int>(mesh.nodes.size()));
      }
  return mesh;
}

}  // namespace defvol
