#pragma once
// The finite-element partition of a lattice (docs/model.md "Finite elements"). The body is the
// lattice's hull, cut into Lagrange hexahedra over blocks of cells: along each axis the cells are
// grouped in twos (quadratic: three masses per axis), with one group of three (cubic) where the
// count is odd and a single cell (linear) where there is only one. Every mass is a node, so an
// element's nodes are the masses of its block. Quadratic elements are what keeps two cells across
// a section from locking in bending (docs/model.md measures the trilinear alternative).
//
// Built once per lattice from its rest geometry, which is axis-aligned and regular: every
// element of one shape shares one table of shape-function gradients.

#include <array>
#include <vector>

namespace defvol {

/// Rest-geometry tables shared by the elements of one shape.
struct FemElementType {
  std::array<int, 3> order{};  ///< polynomial degree along x, y, z: cells of the block (1–3)
  int node_count = 0;  ///< ∏(order + 1); local node (i, j, k) is (i·(oy+1) + j)·(oz+1) + k
  /// Gauss–Legendre points: order + 1 per axis across the section, order along the pipe (x)
  /// where the order is 2 or 3 (reduced there, see makeType)
  int point_count = 0;
  std::vector<double>
      weight;  ///< #Q: quadrature weight × rest volume [m³]; they sum to the block's
  /// #Q × #nodes × 3, ∂N_a/∂X at point q, entry (q·nodes + a)·3 + d [1/m]
  std::vector<double> grad;
  /// #nodes × #nodes × 3, ∂N_a/∂X at node b, entry (b·nodes + a)·3 + d [1/m]
  std::vector<double> node_grad;
  /// #nodes × #nodes, Σ_q w_q ∇N_a·∇N_b at entry b·nodes + a [m]: the rest-geometry part of every
  /// law's stiffness that does not depend on the shape (neo-Hookean: μ times it)
  std::vector<double> gram;

  const double* gradAt(int q) const { return grad.data() + 3 * q * node_count; }
  const double* nodeGradAt(int b) const { return node_grad.data() + 3 * b * node_count; }
};

/// How the cells are grouped into elements.
enum class FemElementKind {
  /// Blocks of two cells per axis (three where the count is odd, one where there is one).
  kQuadratic,
  /// Every cell a trilinear 8-node hexahedron: the element that locks in bending with two cells
  /// across a section (measured 2–4× too stiff, docs/model.md). Kept as the reference that
  /// justifies kQuadratic (`bench fidelity --element trilinear`).
  kTrilinear,
};
const char* toString(FemElementKind kind);

struct FemMesh {
  std::vector<FemElementType> types;
  std::vector<int> element_type;  ///< #E, into types
  std::vector<int> node_offset;   ///< #E + 1: element e's masses are nodes[node_offset[e] ...]
  std::vector<int> nodes;         ///< masses of each element in its local node order

  int elementCount() const { return static_cast<int>(element_type.size()); }
  const FemElementType& typeOf(int e) const { return types[element_type[e]]; }
  const int* nodesOf(int e) const { return nodes.data() + node_offset[e]; }

  /// The partition of a dims lattice (each ≥ 2) with rest spacing lx, ly, lz [m], its masses
  /// indexed (i·ny + j)·nz + k.
  static FemMesh build(const std::array<int, 3>& dims, const std::array<double, 3>& spacing,
                       FemElementKind kind = FemElementKind::kQuadratic);
};

/// How n − 1 cells along an axis are grouped: (first cell, cells) per block, in order.
std::vector<std::array<int, 2>> femBlocks(int masses_along_axis, FemElementKind kind);

}  // namespace defvol
