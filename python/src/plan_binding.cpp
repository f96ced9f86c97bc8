// defvol.plan and the PlanResult class: the planner on a loaded scenario, with the GIL released
// and Ctrl-C honoured, and its outputs as arrays and as the CLI's report.json and path.json.
#include <pybind11/stl.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "core/thread_count.h"
#include "output/json_file.h"
#include "output/path_file.h"
#include "output/report_file.h"
#include "planning/planner_algorithms.h"
#include "python/src/bindings.h"
#include "scenario/scenario_world.h"

namespace defvol::python {

namespace {

/// How often the waiting caller looks for a signal (Ctrl-C) while the planner works.
constexpr auto kSignalPoll = std::chrono::milliseconds(20);

PlannerSettings planSettings(const Scenario& sc, std::optional<std::uint64_t> seed,
                             std::optional<double> time_limit, int threads,
                             const std::optional<std::string>& algorithm) {
  PlannerSettings s = sc.planner;
  if (seed) {
    if (!validSeed(*seed))
      throw py::value_error(std::string("seed: ") + kSeedRule + ", got " + std::to_string(*seed));
    s.seed = *seed;
  }
  if (time_limit) {
    if (!(*time_limit > 0.0) || !(*time_limit <= kMaxTimeLimit))
      throw py::value_error("time_limit: seconds greater than 0 and at most 1e7, got " +
                            std::to_string(*time_limit));
    s.time_limit = *time_limit;
  }
  if (threads < 0)
    throw py::value_error("threads: 0 (every core) or more, got " + std::to_string(threads));
  s.threads = threadCount(threads);
  if (algorithm) {
    const std::optional<PlannerAlgorithm> a = plannerAlgorithm(*algorithm);
    if (!a)
      throw py::value_error("algorithm: unknown planner '" + *algorithm + "'; expected one of " +
                            plannerAlgorithmNames());
    s.algorithm = *a;
  }
  if (Status ok = s.validate(); !ok)
    throw py::value_error(ok.error().message);
  return s;
}

/// Plans on a worker thread while the caller, without the GIL, wakes every kSignalPoll to run
/// Python's signal handlers (only the main thread can): a KeyboardInterrupt stops the planner
/// cleanly and is raised once it has.
PlanResult planHonouringSignals(const Scenario& sc, const PlannerSettings& settings) {
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  bool interrupted = false;
  PlanResult result;
  std::exception_ptr failure;
  {
    const py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        PlanCallbacks callbacks;
        callbacks.stop = &stop;
        result = planScenario(sc, settings, callbacks);
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_one();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished.wait_for(lock, kSignalPoll, [&] { return done; })) {
      if (interrupted)
        continue;
      lock.unlock();
      {
        const py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) {  // the handler raised (KeyboardInterrupt): keep it set
          interrupted = true;
          stop = true;
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupted)
    throw py::error_already_set();
  if (failure)
    std::rethrow_exception(failure);
  return result;
}

std::shared_ptr<PlanOutcome> planScenario(const ScenarioHandle& sc,
                                          std::optional<std::uint64_t> seed,
                                          std::optional<double> time_limit, int threads,
                                          const std::optional<std::string>& algorithm) {
  if (sc->kind != Scenario::Kind::kPlan)
    throw py::value_error(sc->path + ": a 'kind: shapes' scenario has nothing to plan");
  auto outcome = std::make_shared<PlanOutcome>();
  outcome->scenario = sc;
  outcome->settings = planSettings(*sc, seed, time_limit, threads, algorithm);
  outcome->result = planHonouringSignals(*sc, outcome->settings);
  outcome->dense = densePath(outcome->result.path, sc->problem.object);
  return outcome;
}

int massCount(const PlanOutcome& o) {
  const auto& d = o.scenario->problem.object.dims;
  return d[0] * d[1] * d[2];
}

}  // namespace

void bindPlan(py::module_& m) {
  py::class_<PlanOutcome, std::shared_ptr<PlanOutcome>>(
      m, "PlanResult",
      "A plan: its status, the dense path as arrays (empty unless solved), report.json as a "
      "dict and path.json as text, as `defvol plan` writes them.")
      .def_property_readonly("status",
                             [](const PlanOutcome& o) { return toString(o.result.report.status); })
      .def_property_readonly(
          "solved",
          [](const PlanOutcome& o) { return o.result.report.status == PlanStatus::kSolved; })
      .def_property_readonly("message",
                             [](const PlanOutcome& o) { return o.result.report.message; })
      .def_property_readonly("seed", [](const PlanOutcome& o) { return o.settings.seed; })
      .def_property_readonly(
          "positions",
          [](const PlanOutcome& o) { return statesArray(o.dense.world, massCount(o)); },
          "#S x N x 3 mass positions in the world, per dense state [m]")
      .def_property_readonly(
          "constraints",
          [](const PlanOutcome& o) { return constraintsArray(o.dense.configurations); },
          "#S x 5 constraints: x, y, z [m], theta, phi [deg]")
      .def_property_readonly(
          "poses", [](const PlanOutcome& o) { return posesArray(o.dense.configurations); },
          "#S x 7 poses of face A: position x, y, z [m], quaternion w, x, y, z")
      .def_property_readonly(
          "energies",
          [](const PlanOutcome& o) {
            py::array_t<double> e(static_cast<py::ssize_t>(o.result.path.size()));
            for (size_t s = 0; s < o.result.path.size(); ++s)
              e.mutable_at(py::ssize_t(s)) = o.result.path[s].energy;
            return e;
          },
          "#S energies [J]")
      .def_property_readonly(
          "report",
          [](const PlanOutcome& o) {
            return toPython(reportJson(*o.scenario, o.settings, o.result));
          },
          "report.json's content")
      .def_property_readonly(
          "path_json",
          [](const PlanOutcome& o) -> py::object {
            if (o.result.report.status != PlanStatus::kSolved)
              return py::none();
            return py::str(jsonText(pathJson(*o.scenario, o.settings, o.result)));
          },
          "path.json's text, byte for byte as `defvol plan` writes it (None unless solved)")
      .def("__repr__", [](const PlanOutcome& o) {
        return "<defvol.PlanResult " + std::string(toString(o.result.report.status)) + ", " +
               std::to_string(o.result.path.size()) + " states>";
      });

  m.def("plan", &planScenario, py::arg("scenario"), py::kw_only(), py::arg("seed") = py::none(),
        py::arg("time_limit") = py::none(), py::arg("threads") = 0,
        py::arg("algorithm") = py::none(),
        "Plans from the scenario's start to its goal (as `defvol plan`; None: the scenario's "
        "seed, time limit [s] and algorithm; threads 0: every core, the same path for any). "
        "The GIL is released while it plans; Ctrl-C stops it and raises KeyboardInterrupt.");
}

}  // namespace defvol::python
