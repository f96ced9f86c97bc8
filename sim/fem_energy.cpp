#include "sim/fem_energy.h"

#include <Eigen/Eigenvalues>
#include <cassert>
#include <cmath>
#include <limits>

#include "sim/hyperelastic_law.h"

namespace defvol {

using Eigen::Matrix3d;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// F = Σ_a x_a ∇N_aᵀ over the element's nodes, ∇N_a at g[3a..3a+2].
Matrix3d deformationGradient(const Positions& X, const int* nodes, int node_count,
                             const double* g) {
  Matrix3d F = Matrix3d::Zero();
  for (int a = 0; a < node_count; ++a) {
    const double* ga = g + 3 * a;
    const auto x = X.row(nodes[a]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        F(i, j) += x(i) * ga[j];
  }
  return F;
}

// Adds to K (3n × 3n) w × the tangent A contracted with the shape-function gradients g:
// K_ab[i][k] += w Σ_jl g_a[j] A(3i+j, 3k+l) g_b[l], upper node triangle only (a ≤ b).
void addTangent(const Matrix9d& A, const double* g, int n, double w, Eigen::MatrixXd& K) {
  for (int b = 0; b < n; ++b) {
    const double* gb = g + 3 * b;
    double T[9][3];  // T[3i+j][k] = Σ_l A(3i+j, 3k+l) g_b[l]
    for (int p = 0; p < 9; ++p)
      for (int k = 0; k < 3; ++k)
        T[p][k] = w * (A(p, 3 * k) * gb[0] + A(p, 3 * k + 1) * gb[1] + A(p, 3 * k + 2) * gb[2]);
    for (int a = 0; a <= b; ++a) {
      const double* ga = g + 3 * a;
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
          K(3 * a + i, 3 * b + k) +=
              ga[0] * T[3 * i][k] + ga[1] * T[3 * i + 1][k] + ga[2] * T[3 * i + 2][k];
    }
  }
}

}  // namespace

double femEnergy(const Lattice& lattice, const Positions& X) {
  const FemMesh& mesh = *lattice.fem();
  const FemLaw law = lattice.settings().law;
  const Material& material = lattice.settings().material;
  double e = 0.0;
  for (int el = 0; el < mesh.elementCount(); ++el) {
    const FemElementType& t = mesh.typeOf(el);
    const int* nodes = mesh.nodesOf(el);
    for (int q = 0; q < t.point_count; ++q) {
      const Matrix3d F = deformationGradient(X, nodes, t.node_count, t.gradAt(q));
      const double psi = energyDensity(law, material, F);
      if (!std::isfinite(psi))
        return kInf;
      e += t.weight[q] * psi;
    }
  }
  return e;
}

double femEnergyAndGradient(const Lattice& lattice, const Positions& X, Positions& G) {
  const FemMesh& mesh = *lattice.fem();
  const FemLaw law = lattice.settings().law;
  const Material& material = lattice.settings().material;
  G.setZero(X.rows(), 3);
  double e = 0.0;
  Matrix3d P;
  for (int el = 0; el < mesh.elementCount(); ++el) {
    const FemElementType& t = mesh.typeOf(el);
    const int* nodes = mesh.nodesOf(el);
    for (int q = 0; q < t.point_count; ++q) {
      const double* g = t.gradAt(q);
      const Matrix3d F = deformationGradient(X, nodes, t.node_count, g);
      const double psi = energyDensity(law, material, F, &P);
      if (!std::isfinite(psi))
        return kInf;
      const double w = t.weight[q];
      e += w * psi;
      const Matrix3d wP = w * P;
      for (int a = 0; a < t.node_count; ++a) {  // ∂E/∂x_a = w P ∇N_a
        const double* ga = g + 3 * a;
        auto row = G.row(nodes[a]);
        for (int i = 0; i < 3; ++i)
          row(i) += wP(i, 0) * ga[0] + wP(i, 1) * ga[1] + wP(i, 2) * ga[2];
      }
    }
  }
  return e;
}

void femElementHessian(const Lattice& lattice, int element, const Positions& X, HessianModel model,
                       Eigen::MatrixXd& K) {
  const FemMesh& mesh = *lattice.fem();
  const FemElementType& t = mesh.typeOf(element);
  const int* nodes = mesh.nodesOf(element);
  const int n = t.node_count;
  K.setZero(3 * n, 3 * n);
  Matrix9d A;
  for (int q = 0; q < t.point_count; ++q) {
    const double* g = t.gradAt(q);
    const Matrix3d F = deformationGradient(X, nodes, n, g);
    energyDensity(lattice.settings().law, lattice.settings().material, F, nullptr, &A);
    if (model != HessianModel::kExact)
      A = projectedTangent(A);
    addTangent(A, g, n, t.weight[q], K);
  }
  K.triangularView<Eigen::StrictlyLower>() = K.transpose();
}

Eigen::VectorXd femMassStrain(const Lattice& lattice, const Positions& X) {
  const FemMesh& mesh = *lattice.fem();
  Eigen::VectorXd out = Eigen::VectorXd::Zero(lattice.massCount());
  for (int el = 0; el < mesh.elementCount(); ++el) {
    const FemElementType& t = mesh.typeOf(el);
    const int* nodes = mesh.nodesOf(el);
    for (int b = 0; b < t.node_count; ++b) {
      const Matrix3d F = deformationGradient(X, nodes, t.node_count, t.nodeGradAt(b));
      const Matrix3d E = 0.5 * (F.transpose() * F - Matrix3d::Identity());
      double& m = out(nodes[b]);
      if (!E.allFinite()) {  // a non-finite shape must fail every strain limit
        m = kInf;
        continue;
      }
      Eigen::SelfAdjointEigenSolver<Matrix3d> eig;
      eig.computeDirect(E, Eigen::EigenvaluesOnly);  // closed form, ascending
      const Eigen::Vector3d principal = eig.eigenvalues();
      const double s = std::abs(principal(0)) > std::abs(principal(2)) ? principal(0)
                                                                        : principal(2);
      if (std::abs(s) > std::abs(m))
        m = s;
    }
  }
  return out;
}

}  // namespace defvol
