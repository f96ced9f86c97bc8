#include "body/centre_line.h"

namespace defvol {

Eigen::MatrixX3d centreLine(const Lattice& lattice, const Positions& X) {
  Eigen::MatrixX3d C = Eigen::MatrixX3d::Zero(lattice.nx(), 3);
  for (int i = 0; i < lattice.nx(); ++i) {
    for (int j = 0; j < lattice.ny(); ++j)
      for (int k = 0; k < lattice.nz(); ++k)
        C.row(i) += X.row(lattice.index(i, j, k));
    C.row(i) /= static_cast<double>(lattice.ny() * lattice.nz());
  }
  return C;
}

}  // namespace defvol
