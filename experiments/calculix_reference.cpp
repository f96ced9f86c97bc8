#include "experiments/calculix_reference.h"

#include <fmt/core.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/external_program.h"
#include "core/subprocess.h"

namespace defvol {

namespace fs = std::filesystem;

namespace {

int nodeId(const CalculixBar& bar, int i, int j, int k) {
  const int ny = bar.elements[1] + 1, nz = bar.elements[2] + 1;
  return 1 + (i * ny + j) * nz + k;
}

}  // namespace

std::string calculixDeck(const CalculixBar& bar, const PipeConstraint& c,
                         const std::string& title) {
  const auto& n = bar.elements;
  const auto& s = bar.size;
  std::string deck = "*HEADING\n" + title + "\n*NODE, NSET=NALL\n";
  // Node coordinates as the lattice's rest positions: face A centred on the origin.
  auto position = [&](int i, int j, int k) {
    return Eigen::Vector3d(s[0] * i / n[0], s[1] * (double(j) / n[1] - 0.5),
                           s[2] * (double(k) / n[2] - 0.5));
  };
  for (int i = 0; i <= n[0]; ++i)
    for (int j = 0; j <= n[1]; ++j)
      for (int k = 0; k <= n[2]; ++k) {
        const Eigen::Vector3d p = position(i, j, k);
        deck += fmt::format("{}, {:.17g}, {:.17g}, {:.17g}\n", nodeId(bar, i, j, k), p.x(), p.y(),
                            p.z());
      }
  deck += "*ELEMENT, TYPE=C3D8I, ELSET=EALL\n";
  int e = 1;
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k, ++e) {
        // C3D8 order: the k face counter-clockwise seen from +z, then the k + 1 face.
        deck += fmt::format("{}, {}, {}, {}, {}, {}, {}, {}, {}\n", e, nodeId(bar, i, j, k),
                            nodeId(bar, i + 1, j, k), nodeId(bar, i + 1, j + 1, k),
                            nodeId(bar, i, j + 1, k), nodeId(bar, i, j, k + 1),
                            nodeId(bar, i + 1, j, k + 1), nodeId(bar, i + 1, j + 1, k + 1),
                            nodeId(bar, i, j + 1, k + 1));
      }
  deck += "*NSET, NSET=FACEA\n";
  for (int j = 0; j <= n[1]; ++j)
    for (int k = 0; k <= n[2]; ++k)
      deck += fmt::format("{},\n", nodeId(bar, 0, j, k));
  deck += fmt::format(
      "*MATERIAL, NAME=BAR\n*ELASTIC\n{0:.17g}, {1:.17g}\n*SOLID SECTION, ELSET=EALL, "
      "MATERIAL=BAR\n*BOUNDARY\nFACEA, 1, 3\n*STEP, NLGEOM, INC=100000\n*STATIC\n{2:.17g}, "
      "1.0, 1e-6, {2:.17g}\n*BOUNDARY\n",
      bar.young, bar.poisson, 1.0 / bar.increments);
  const Eigen::Matrix3d R = c.rotation();
  const Eigen::Vector3d centre0(s[0], 0.0, 0.0);
  for (int j = 0; j <= n[1]; ++j)
    for (int k = 0; k <= n[2]; ++k) {
      const Eigen::Vector3d p = position(n[0], j, k);
      const Eigen::Vector3d u = c.centre() + R * (p - centre0) - p;
      for (int d = 0; d < 3; ++d)
        deck += fmt::format("{}, {}, {}, {:.17g}\n", nodeId(bar, n[0], j, k), d + 1, d + 1, u[d]);
    }
  deck += "*EL PRINT, ELSET=EALL, TOTALS=ONLY\nELSE\n*END STEP\n";
  return deck;
}

Result<double> calculixEnergy(const std::string& dat) {
  // The block reads "total internal energy ... time t" and, on the next line, the value; the
  // last block is the end of the step.
  const size_t at = dat.rfind("internal energy");
  if (at == std::string::npos)
    return Error{"the CalculiX output has no internal energy (did the step converge?)"};
  std::istringstream rest(dat.substr(dat.find('\n', at) + 1));
  double energy = 0.0;
  if (!(rest >> energy) || !std::isfinite(energy))
    return Error{"the CalculiX output's internal energy is not a number"};
  return energy;
}

Result<double> runCalculix(const std::string& ccx, const std::string& dir, const std::string& name,
                           const CalculixBar& bar, const PipeConstraint& constraint) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path inp = fs::path(dir) / (name + ".inp");
  {
    std::ofstream f(inp);
    f << calculixDeck(bar, constraint, "defvol bench fidelity: " + name);
    if (!f.flush())
      return Error{"cannot write " + inp.string()};
  }
  // CalculiX writes its files beside the job in the working directory.
  const Result<ProgramOutput> ran = runProgram({ccx, name}, dir);
  if (!ran)
    return ran.error();
  const fs::path log = fs::path(dir) / (name + ".log");
  std::ofstream(log) << ran.value().out << ran.value().err;
  if (ran.value().exit_code != 0)
    return Error{"ccx failed on " + inp.string() + " (exit status " +
                 std::to_string(ran.value().exit_code) + "; see " + log.string() + ")"};
  const fs::path dat = fs::path(dir) / (name + ".dat");
  std::ifstream f(dat);
  std::stringstream text;
  text << f.rdbuf();
  if (!f)
    return Error{"cannot read " + dat.string()};
  Result<double> e = calculixEnergy(text.str());
  if (!e)
    return Error{dat.string() + ": " + e.error().message};
  return e;
}

}  // namespace defvol
