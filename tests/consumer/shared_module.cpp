// Linked into a shared object with every defvol library taken whole, as the Python module links
// them: an object in them compiled without -fPIC fails that link ("relocation R_X86_64_32 against
// ... can not be used when making a shared object; recompile with -fPIC").
#include "body/lattice.h"

extern "C" int defvol_consumer_default_masses() {
  return defvol::LatticeSettings{}.dims[0] * defvol::LatticeSettings{}.dims[1] *
         defvol::LatticeSettings{}.dims[2];
}
