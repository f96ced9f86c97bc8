// defvol.render, defvol.snapshots, defvol.read_path and defvol.read_png: figures drawn in memory
// by the CLI's renderer (drawFigure), returned as H x W x 4 uint8 arrays.
#include <pybind11/stl.h>

#include <cstring>
#include <optional>

#include "output/figures.h"
#include "output/path_file.h"
#include "output/render_pipeline.h"
#include "python/src/bindings.h"
#include "render/png_io.h"

namespace defvol::python {

namespace {

/// An image as a new (height, width, 4) uint8 array, row 0 at the top (as PNG stores it).
py::array_t<std::uint8_t> imageArray(const render::Image& image) {
  py::array_t<std::uint8_t> a({static_cast<py::ssize_t>(image.height),
                               static_cast<py::ssize_t>(image.width), py::ssize_t{4}});
  std::memcpy(a.mutable_data(), image.rgba.data(), image.rgba.size());
  return a;
}

/// The render options a call asks for: the scenario's `render:` section, then the arguments.
struct FigureArgs {
  std::optional<int> width, height, count;
  std::optional<std::string> style;
  std::optional<bool> strain_colours;
  int samples = 4;
  bool shadows = true;
};

RenderOptions renderOptions(const Scenario& sc, const FigureArgs& a) {
  RenderOptions o = sc.render;
  for (const auto& [value, name] : {std::pair{a.width, "width"}, std::pair{a.height, "height"}}) {
    if (value && (*value < render::kMinImageSide || *value > render::kMaxImageSide))
      throw py::value_error(std::string(name) + ": " + std::to_string(*value) +
                            " pixels is outside 16 to 8192");
  }
  o.width = a.width.value_or(o.width);
  o.height = a.height.value_or(o.height);
  if (a.count) {
    if (*a.count < 1 || *a.count > 64)
      throw py::value_error("count: 1 to 64 states, got " + std::to_string(*a.count));
    o.snapshots = *a.count;
  }
  if (a.style) {
    if (*a.style != "overlay" && *a.style != "panels")
      throw py::value_error("style: 'overlay' or 'panels', got '" + *a.style + "'");
    o.snapshot_style = *a.style == "overlay" ? RenderOptions::SnapshotStyle::kOverlay
                                             : RenderOptions::SnapshotStyle::kPanels;
  }
  o.strain_colours = a.strain_colours.value_or(o.strain_colours);
  if (a.samples != 1 && a.samples != 2 && a.samples != 4 && a.samples != 8)
    throw py::value_error("samples: 1, 2, 4 or 8, got " + std::to_string(a.samples));
  return o;
}

/// Draws the figure with a renderer of its own (an OSMesa context: nothing shared between
/// calls, so a figure never depends on what was drawn before it).
render::Image drawOrRaise(const Scenario& sc, const FigureSpec& spec, const FigureArgs& a) {
  render::RendererSettings settings;
  settings.samples = a.samples;
  settings.shadows = a.shadows;
  std::string error;
  render::Image image;
  {
    const py::gil_scoped_release release;
    auto renderer = render::SceneRenderer::create(settings);
    if (!renderer) {
      error = renderer.error().message;
    } else {
      const Lattice lattice = Lattice::create(sc.problem.object).value();  // loaded: valid
      image = drawFigure(*renderer.value(), sc, lattice, spec);
      if (image.empty())
        error = renderer.value()->lastError();
    }
  }
  if (!error.empty())
    throw std::runtime_error("defvol.render: " + error);
  return image;
}

py::array_t<std::uint8_t> renderStates(const ScenarioHandle& sc, const py::handle& states,
                                       const FigureArgs& a,
                                       const std::optional<std::vector<std::string>>& labels,
                                       const std::string& caption, bool number_states) {
  const auto& d = sc->problem.object.dims;
  const RenderOptions o = renderOptions(*sc, a);
  FigureSpec spec;
  spec.style = o.snapshot_style;
  spec.width = o.width;
  spec.height = o.height;
  spec.strain_range = o.strain_colours ? sc->problem.limits.strain : 0.0;
  spec.caption = caption;
  spec.number_states = number_states;
  std::vector<Positions> X = statesFromArray(states, d[0] * d[1] * d[2], "states");
  if (labels && labels->size() != X.size())
    throw py::value_error("labels: one per state, " + std::to_string(X.size()) + ", got " +
                          std::to_string(labels->size()));
  for (size_t s = 0; s < X.size(); ++s)
    spec.states.push_back({std::move(X[s]), labels ? (*labels)[s] : std::string()});
  return imageArray(drawOrRaise(*sc, spec, a));
}

py::array_t<std::uint8_t> renderSnapshots(const ScenarioHandle& sc, const DensePath& path,
                                          const FigureArgs& a) {
  if (sc->problem.object.dims != path.dims)
    throw py::value_error(
        "the path's lattice is not the scenario's: render a path with the "
        "scenario it was planned for");
  if (path.world.empty())
    throw py::value_error("the path has no states (the plan was not solved)");
  const RenderOptions o = renderOptions(*sc, a);
  FigureSpec spec;
  {
    const py::gil_scoped_release release;  // resampling re-minimizes between states
    const Lattice lattice = Lattice::create(sc->problem.object).value();
    spec = pathSnapshots(*sc, lattice, path, o);
  }
  return imageArray(drawOrRaise(*sc, spec, a));
}

DensePath readPathOrRaise(const std::string& file) {
  Result<DensePath> p = readPathFile(file);
  if (!p)
    throw py::value_error(p.error().message);
  return std::move(p.value());
}

}  // namespace

void bindRender(py::module_& m) {
  py::class_<DensePath>(m, "Path", "A path.json read back: its dense states in the world.")
      .def_property_readonly("scenario_file", [](const DensePath& p) { return p.scenario_file; })
      .def_property_readonly("scenario_name", [](const DensePath& p) { return p.scenario_name; })
      .def_property_readonly("dims", [](const DensePath& p) { return p.dims; })
      .def_property_readonly("spacing", [](const DensePath& p) { return p.spacing; })
      .def_property_readonly("positions",
                             [](const DensePath& p) {
                               return statesArray(p.world, p.dims[0] * p.dims[1] * p.dims[2]);
                             })
      .def_property_readonly("constraints",
                             [](const DensePath& p) { return constraintsArray(p.configurations); })
      .def_property_readonly("poses",
                             [](const DensePath& p) { return posesArray(p.configurations); });

  m.def("read_path", &readPathOrRaise, py::arg("path"),
        "Reads a path.json (ValueError naming the file, the state and the key when it is bad).");

  m.def(
      "render",
      [](const ScenarioHandle& sc, const py::handle& states, std::optional<int> width,
         std::optional<int> height, std::optional<std::string> style,
         std::optional<bool> strain_colours, std::optional<std::vector<std::string>> labels,
         const std::string& caption, bool number_states, int samples, bool shadows) {
        const FigureArgs a{width, height, std::nullopt, style, strain_colours, samples, shadows};
        return renderStates(sc, states, a, labels, caption, number_states);
      },
      py::arg("scenario"), py::arg("states"), py::arg("width") = py::none(),
      py::arg("height") = py::none(), py::kw_only(), py::arg("style") = py::none(),
      py::arg("strain_colours") = py::none(), py::arg("labels") = py::none(),
      py::arg("caption") = "", py::arg("number_states") = true, py::arg("samples") = 4,
      py::arg("shadows") = true,
      "Draws the scenario's obstacles and the given states (#N x 3 or #S x N x 3 world "
      "positions), overlaid (earlier ones fainter) or in panels, as an H x W x 4 uint8 array. "
      "None: the scenario's render settings. One state is drawn as `defvol render` draws a "
      "frame framed on it.");

  m.def(
      "snapshots",
      [](const ScenarioHandle& sc, const py::object& path, std::optional<int> count,
         std::optional<std::string> style, std::optional<int> width, std::optional<int> height,
         std::optional<bool> strain_colours, int samples, bool shadows) {
        const FigureArgs a{width, height, count, style, strain_colours, samples, shadows};
        if (py::isinstance<PlanOutcome>(path))
          return renderSnapshots(sc, path.cast<const PlanOutcome&>().dense, a);
        return renderSnapshots(sc, path.cast<const DensePath&>(), a);
      },
      py::arg("scenario"), py::arg("path"), py::kw_only(), py::arg("count") = py::none(),
      py::arg("style") = py::none(), py::arg("width") = py::none(), py::arg("height") = py::none(),
      py::arg("strain_colours") = py::none(), py::arg("samples") = 4, py::arg("shadows") = true,
      "The snapshot figure of a PlanResult or a Path, as `defvol render` writes snapshots.png: "
      "count states at even spacing along it.");

  m.def(
      "read_png",
      [](const std::string& file) {
        Result<render::Image> image = render::readPng(file);
        if (!image)
          throw py::value_error(image.error().message);
        return imageArray(image.value());
      },
      py::arg("path"), "Reads an RGBA PNG (as defvol writes them) into an H x W x 4 uint8 array.");
}

}  // namespace defvol::python
