// Scene files and runs for Python: the command line's loading (the same checks and
// messages) and its run (the same results, bit for bit, for the same seed), with the GIL
// released while histories are traced and Ctrl-C (KeyboardInterrupt) stopping the run at
// the next chunk, as SIGINT stops `stokeslux run`.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "cli/results_table.h"
#include "io/results_csv.h"
#include "io/results_json.h"
#include "io/scene_file.h"
#include "python/bindings.h"
#include "run/progress_reporter.h"
#include "run/runner.h"

namespace stokeslux::python {

namespace py = pybind11;

namespace {

// (key, value, option): option names where the override came from in messages ("set").
using OverrideTuple = std::tuple<std::string, std::string, std::string>;

std::vector<Override> overrides(const std::vector<OverrideTuple>& in) {
  std::vector<Override> out;
  for (const auto& [key, value, option] : in)
    out.push_back({key, value, option});
  return out;
}

// The run on a thread of its own while the calling (main) thread, holding the GIL only
// for that, looks for Python's signals every 50 ms: a KeyboardInterrupt sets the
// runner's interrupt flag (its exception cleared: the results say they are interrupted).
void run_watching_signals(const Scene& scene, RunSettings& settings, RunResult& result) {
  std::atomic<bool> stop{false};
  settings.interrupt = &stop;
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false, interrupted = false;
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        result = run_simulation(scene, settings);
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_one();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!done) {
      finished.wait_for(lock, std::chrono::milliseconds(50));
      if (done || interrupted) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        // Only the main thread sees signals; elsewhere this is always 0.
        if (PyErr_CheckSignals() != 0) {
          // A KeyboardInterrupt becomes the results so far; another signal handler's
          // exception stops the run too, and goes through below.
          if (PyErr_ExceptionMatches(PyExc_KeyboardInterrupt)) PyErr_Clear();
          interrupted = true;
          stop = true;
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (PyErr_Occurred()) throw py::error_already_set();
  if (error) {
    try {
      std::rethrow_exception(error);
    } catch (const RunInterrupted&) {
      // Nothing done yet: the interrupt is the caller's, as Python's own would be.
      PyErr_SetNone(PyExc_KeyboardInterrupt);
      throw py::error_already_set();
    }
  }
}

// Each camera's pixels as numpy arrays of shape (height, width), rows from the top, as
// in its EXR: {name: {S0, S1, S2, S3, L_scalar, dL and each one's _err}}, the planes the
// run computed (S0..S3 with polarized transport, L_scalar with scalar, dL with both).
py::dict camera_planes(const RunResult& r) {
  py::dict cameras;
  for (const CameraResult& c : r.cameras) {
    py::dict planes;
    const auto put = [&](const std::string& name, const std::vector<Estimate>& image) {
      if (image.empty()) return;
      py::array_t<double> mean({c.height, c.width}), err({c.height, c.width});
      double* m = mean.mutable_data();
      double* e = err.mutable_data();
      for (std::size_t p = 0; p < image.size(); ++p) {
        m[p] = image[p].mean;
        e[p] = image[p].err;
      }
      planes[py::str(name)] = mean;
      planes[py::str(fmt::format("{}_err", name))] = err;
    };
    for (int i = 0; i < 4; ++i)
      put(fmt::format("S{}", i), c.stokes[i]);
    put("L_scalar", c.scalar);
    put("dL", c.diff);
    cameras[py::str(c.name)] = planes;
  }
  return cameras;
}

py::dict run(const SceneFile& file, std::uint64_t histories, std::int64_t seed, int threads,
             bool progress, const std::string& scene_path) {
  RunSettings settings;
  settings.simulation = file.settings;
  // As --histories and --seed do (cli/run_options.cpp).
  if (histories > 0) {
    settings.simulation.histories = histories;
    settings.simulation.histories_given = true;
  }
  if (seed >= 0) settings.simulation.seed = static_cast<std::uint64_t>(seed);
  settings.threads = threads;
  ProgressReporter reporter;
  if (progress) settings.progress = [&](const Progress& p) { reporter(p); };
  RunResult result;
  run_watching_signals(file.scene, settings, result);
  if (progress) reporter.finish();
  std::ostringstream json;
  write_results_json(json, file.scene, result, scene_path);
  py::dict out;
  out["json"] = json.str();
  out["cameras"] = camera_planes(result);
  out["csv"] = results_csv(file.scene, result);
  out["table"] = results_table(file.scene, result);
  out["checks"] = checks_table(file.scene, result);
  out["warnings"] = failed_checks(file.scene, result);
  return out;
}

// The names of a scene's detectors or grids, in order.
template <typename Named>
std::vector<std::string> names_of(const std::vector<Named>& items) {
  std::vector<std::string> names;
  for (const Named& item : items)
    names.push_back(item.name);
  return names;
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<SceneFile>(m, "LoadedScene", "A scene file read and checked")
      .def_readonly("path", &SceneFile::path)
      .def_readonly("warnings", &SceneFile::warnings)
      .def_property_readonly("detector_names",
                             [](const SceneFile& f) { return names_of(f.scene.detectors); })
      .def_property_readonly("grid_names",
                             [](const SceneFile& f) { return names_of(f.scene.grids); })
      .def_property_readonly("material_names",
                             [](const SceneFile& f) { return f.scene.material_names; })
      .def_property_readonly("histories", [](const SceneFile& f) { return f.settings.histories; })
      .def_property_readonly("seed", [](const SceneFile& f) { return f.settings.seed; })
      .def_property_readonly("estimator",
                             [](const SceneFile& f) { return f.settings.estimator_label(); })
      .def_property_readonly("polarization", [](const SceneFile& f) {
        return polarization_name(f.settings.polarization);
      });
  m.def(
      "load_scene",
      [](const std::string& path, const std::vector<OverrideTuple>& o) {
        return load_scene_file(path, overrides(o));
      },
      py::arg("path"), py::arg("overrides"));
  m.def(
      "load_scene_text",
      [](const std::string& text, const std::string& name, const std::vector<OverrideTuple>& o) {
        return load_scene_text(text, name, overrides(o));
      },
      py::arg("text"), py::arg("name"), py::arg("overrides"));
  m.def("run", &run, py::arg("scene"), py::arg("histories"), py::arg("seed"), py::arg("threads"),
        py::arg("progress"), py::arg("scene_path"),
        "Runs the scene; returns the results JSON (as `run --out` writes it), the CSV, the "
        "console table, the checks table and the warnings of failed checks");
}

}  // namespace stokeslux::python
