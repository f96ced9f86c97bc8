// The compiled half of `import defvol` (python/defvol/__init__.py adds the Python-side classes).
#include "python/src/bindings.h"

PYBIND11_MODULE(_defvol, m) {
  m.doc() = "defvol: quasi-static path planning for deformable volumes (README \"Python\").";
  defvol::python::bindScenario(m);
  defvol::python::bindMinimize(m);
  defvol::python::bindPlan(m);
  defvol::python::bindRender(m);
}
