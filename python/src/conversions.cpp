#include <cassert>
#include <cstring>

#include "output/path_file.h"
#include "python/src/bindings.h"

namespace defvol::python {

py::object toPython(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

py::array_t<double> positionsArray(const Positions& X) {
  py::array_t<double> a({static_cast<py::ssize_t>(X.rows()), py::ssize_t{3}});
  std::memcpy(a.mutable_data(), X.data(), sizeof(double) * size_t(X.size()));
  return a;
}

py::array_t<double> statesArray(const std::vector<Positions>& states, int masses) {
  py::array_t<double> a(
      {static_cast<py::ssize_t>(states.size()), static_cast<py::ssize_t>(masses), py::ssize_t{3}});
  double* out = a.mutable_data();
  for (const Positions& X : states) {
    assert(X.rows() == masses);
    std::memcpy(out, X.data(), sizeof(double) * size_t(X.size()));
    out += X.size();
  }
  return a;
}

std::vector<Positions> statesFromArray(const py::handle& array, int masses,
                                       const std::string& what) {
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const Array a = Array::ensure(array);
  if (!a)
    throw py::value_error(what + ": expected an array of numbers of shape (N, 3) or (S, N, 3)");
  const bool one = a.ndim() == 2;
  if ((a.ndim() != 2 && a.ndim() != 3) || a.shape(a.ndim() - 1) != 3 ||
      a.shape(a.ndim() - 2) != masses || (!one && a.shape(0) < 1)) {
    std::string shape;
    for (py::ssize_t d = 0; d < a.ndim(); ++d)
      shape += (d ? ", " : "") + std::to_string(a.shape(d));
    throw py::value_error(what + ": expected shape (" + std::to_string(masses) + ", 3) or (S, " +
                          std::to_string(masses) + ", 3), one row per mass of the lattice in its " +
                          "index order (docs/model.md); got (" + shape + ")");
  }
  const py::ssize_t count = one ? 1 : a.shape(0);
  const double* in = a.data();
  std::vector<Positions> states;
  for (py::ssize_t s = 0; s < count; ++s) {
    Positions X(masses, 3);
    std::memcpy(X.data(), in, sizeof(double) * size_t(X.size()));
    if (!X.allFinite())
      throw py::value_error(what + ": state " + std::to_string(s) +
                            " holds a value that is not finite (NaN or infinity)");
    in += X.size();
    states.push_back(std::move(X));
  }
  return states;
}

namespace {

/// n numbers per configuration, taken from its path.json form by `row`.
template <typename Row>
py::array_t<double> configurationRows(const std::vector<Configuration>& configurations, int n,
                                      Row row) {
  py::array_t<double> a({static_cast<py::ssize_t>(configurations.size()), py::ssize_t{n}});
  auto out = a.mutable_unchecked<2>();
  for (size_t s = 0; s < configurations.size(); ++s) {
    const std::vector<double> values = row(configurationJson(configurations[s]));
    for (int k = 0; k < n; ++k)
      out(py::ssize_t(s), k) = values[size_t(k)];
  }
  return a;
}

}  // namespace

py::array_t<double> constraintsArray(const std::vector<Configuration>& configurations) {
  return configurationRows(configurations, 5, [](const nlohmann::json& j) {
    const nlohmann::json& k = j.at("constraint");
    return std::vector<double>{k.at("x"), k.at("y"), k.at("z"), k.at("theta"), k.at("phi")};
  });
}

py::array_t<double> posesArray(const std::vector<Configuration>& configurations) {
  return configurationRows(configurations, 7, [](const nlohmann::json& j) {
    std::vector<double> v = j.at("position").get<std::vector<double>>();
    for (double q : j.at("quaternion").get<std::vector<double>>())
      v.push_back(q);
    return v;
  });
}

}  // namespace defvol::python
