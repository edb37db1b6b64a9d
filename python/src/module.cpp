// dexcube._core: the C++ half of the Python module (python/dexcube/ holds
// the other half, the typed results and the docstrings users read). It
// loads scenarios with the command's loader and runs the command's tasks
// (dexcube/scenarios/tasks.hpp), so every number is the one `dexcube ...
// --json` writes; only eval_points is new code, the command's `eval` loop
// over many points.
//
// A task runs on a thread of its own while the calling thread waits with
// the GIL released, waking every 50 ms to hand progress lines to the
// Python callback and to let Python run its signal handlers: a Ctrl-C
// (KeyboardInterrupt) sets the tasks' stop flag, the task stops as at a
// time limit with its proven bounds, and the caller gets them with
// `interrupted` set (python/dexcube/__init__.py raises dexcube.Interrupted,
// a KeyboardInterrupt, carrying them).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <signal.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "dexcube/criterion.hpp"
#include "dexcube/scenarios/output.hpp"
#include "dexcube/scenarios/output_file.hpp"
#include "dexcube/scenarios/scenario.hpp"
#include "dexcube/scenarios/tasks.hpp"
#include "dexcube/verify.hpp"

namespace py = pybind11;

namespace dexcube::python {
namespace {

using scenarios::Override;
using scenarios::Scenario;
using scenarios::ScenarioError;

// dexcube.ScenarioError, a ValueError with the loader's file, key and message.
PyObject* g_scenario_error = nullptr;

// A loaded scenario, shared by the Python objects that hold it.
struct PyScenario {
  std::shared_ptr<const Scenario> s;
};

using OverrideRows = std::vector<std::tuple<std::string, std::string, std::string>>;  // key, value, origin

std::vector<Override> to_overrides(const OverrideRows& rows) {
  std::vector<Override> out;
  for (const auto& [key, value, origin] : rows) out.push_back({key, value, origin});
  return out;
}

PyScenario load_file(const std::string& path, const OverrideRows& overrides) {
  return {std::make_shared<const Scenario>(scenarios::load_scenario(path, to_overrides(overrides)))};
}

PyScenario load_text(const std::string& text, const std::string& name, const OverrideRows& overrides) {
  return {std::make_shared<const Scenario>(scenarios::parse_scenario(text, name, to_overrides(overrides)))};
}

// The same scenario parsed again from its text with more overrides after
// its own: what the command's --center, --edge, --threads and --time-limit do.
PyScenario with_overrides(const PyScenario& p, const OverrideRows& more) {
  std::vector<Override> all = p.s->overrides;
  const std::vector<Override> extra = to_overrides(more);
  all.insert(all.end(), extra.begin(), extra.end());
  return {std::make_shared<const Scenario>(scenarios::parse_scenario(*p.s->source, p.s->file, all))};
}

// OutputFile installs the command's SIGINT/SIGTERM/SIGHUP handlers (they
// remove its temporary file); in Python the interpreter's own handlers
// must stay, so they are put back at once.
std::unique_ptr<scenarios::OutputFile> open_output(const std::string& path, const std::string& flag) {
  struct sigaction saved[3];
  const int signals[3] = {SIGINT, SIGTERM, SIGHUP};
  for (int i = 0; i < 3; ++i) ::sigaction(signals[i], nullptr, &saved[i]);
  std::unique_ptr<scenarios::OutputFile> f;
  try {
    f = std::make_unique<scenarios::OutputFile>(path, flag);
  } catch (const std::runtime_error& e) {
    for (int i = 0; i < 3; ++i) ::sigaction(signals[i], &saved[i], nullptr);
    throw py::value_error(e.what());
  }
  for (int i = 0; i < 3; ++i) ::sigaction(signals[i], &saved[i], nullptr);
  return f;
}

// Tasks running in this process: the stop flag is the process's, so it is
// cleared only when none runs.
std::mutex g_runs_mutex;
int g_runs = 0;

struct RunRequest {
  std::string task;  // "verify", "pave" or "solve" (the scenario's task.kind)
  bool single = false;
  bool boxes = false;
  std::string certificate;  // a path, or empty
  std::string csv;          // a path, or empty
  std::string local = "nlopt";
  bool sampling = false;
  std::size_t samples = 100'000;
  std::string pattern = "sobol";
};

// A paving's box lists ("inner_boxes", ...: [[lo, hi], ...] per box) as
// float arrays of shape (n, d, 2), taken out of the JSON: a million boxes
// through JSON text would cost many times the paving itself.
py::dict take_boxes(nlohmann::json& result) {
  py::dict out;
  const auto d = static_cast<py::ssize_t>(result.value("dimension", 3));
  for (const char* key : {"inner_boxes", "boundary_boxes", "outer_boxes", "unfinished_boxes"}) {
    const auto it = result.find(key);
    if (it == result.end() || !it->is_array()) continue;
    const auto n = static_cast<py::ssize_t>(it->size());
    py::array_t<double> boxes({n, d, py::ssize_t{2}});
    double* at = boxes.mutable_data();
    for (const nlohmann::json& box : *it) {
      for (const nlohmann::json& side : box) {
        *at++ = side[0].get<double>();
        *at++ = side[1].get<double>();
      }
    }
    out[key] = boxes;
    result.erase(it);
  }
  return out;
}

// (result JSON text without its box lists, those boxes, summary text, interrupted)
std::tuple<std::string, py::dict, std::string, bool> run_task(const PyScenario& p, const RunRequest& req,
                                                    const py::object& progress) {
  using namespace scenarios;
  const Scenario& s = *p.s;
  TaskFunction task = nullptr;
  if (req.task == "verify") task = run_verify;
  if (req.task == "pave") task = run_pave;
  if (req.task == "solve") task = find_task(s.task.kind);
  if (task == nullptr) throw py::value_error("no task '" + req.task + "' for " + to_string(s.task.kind));
  // The command's checks before a run (main.cpp's run()).
  if (!req.certificate.empty()) {
    if (const std::string why = certificate_refusal(task, s, req.sampling); !why.empty()) {
      throw py::value_error("certificate: " + why);
    }
  }
  if (!req.csv.empty() && s.task.kind != TaskKind::Sweep) {
    throw py::value_error(std::string("csv: only a sweep (task.kind = \"sweep\") writes a table; this scenario's "
                                      "task.kind is \"") + to_string(s.task.kind) + "\"");
  }
  std::unique_ptr<OutputFile> certificate_file, csv_file;
  if (!req.certificate.empty()) certificate_file = open_output(req.certificate, "certificate");
  if (!req.csv.empty()) csv_file = open_output(req.csv, "csv");

  TaskFlags flags;
  flags.single = req.single;
  flags.write_boxes = req.boxes;
  flags.local = req.local == "ipopt" ? LocalSolver::Ipopt : LocalSolver::Nlopt;
  flags.sampling = req.sampling;
  flags.samples = req.samples;
  flags.pattern = req.pattern == "grid" ? SamplePattern::Grid : SamplePattern::Sobol;
  flags.csv = req.csv;
  flags.certificate = certificate_file != nullptr;

  char* summary_buffer = nullptr;
  std::size_t summary_size = 0;
  std::FILE* summary = ::open_memstream(&summary_buffer, &summary_size);
  if (summary == nullptr) throw std::runtime_error("cannot open a memory stream for the summary");

  std::mutex mutex;
  std::condition_variable cv;
  bool done = false;
  std::optional<std::string> line;  // the newest progress line not handed over yet
  nlohmann::json result, certificate;
  std::string csv;
  std::exception_ptr failure;
  {
    const std::lock_guard lock(g_runs_mutex);
    if (g_runs++ == 0) clear_interrupt();
  }
  const bool wants_progress = !progress.is_none();
  std::thread worker([&] {
    try {
      TaskContext ctx{s, summary, wants_progress, flags, nullptr, certificate_file ? &certificate : nullptr,
                      csv_file ? &csv : nullptr};
      ctx.progress_sink = [&](const std::string& text) {
        const std::lock_guard lock(mutex);
        line = text;
      };
      result = task(ctx);
    } catch (...) {
      failure = std::current_exception();
    }
    const std::lock_guard lock(mutex);
    done = true;
    cv.notify_all();
  });
  bool interrupted = false;
  std::optional<py::error_already_set> python_error;  // a callback's or a signal handler's other than Ctrl-C
  while (true) {
    std::optional<std::string> shown;
    bool finished = false;
    {
      py::gil_scoped_release released;
      std::unique_lock lock(mutex);
      cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; });
      finished = done;
      shown.swap(line);
    }
    if (shown && wants_progress && !python_error) {
      try {
        progress(*shown);
      } catch (py::error_already_set& e) {
        // Ctrl-C while the callback ran is Ctrl-C; any other error the
        // callback raises stops the task too and is raised after it.
        if (e.matches(PyExc_KeyboardInterrupt)) {
          interrupted = true;
        } else {
          python_error.emplace(std::move(e));
        }
        request_interrupt();
      }
    }
    if (finished) break;
    if (PyErr_CheckSignals() != 0) {
      if (PyErr_ExceptionMatches(PyExc_KeyboardInterrupt)) {
        PyErr_Clear();
        interrupted = true;
      } else if (!python_error) {
        python_error.emplace();
      } else {
        PyErr_Clear();
      }
      request_interrupt();
    }
  }
  worker.join();
  {
    const std::lock_guard lock(g_runs_mutex);
    if (--g_runs == 0) clear_interrupt();
  }
  std::fclose(summary);
  std::string summary_text(summary_buffer, summary_size);
  std::free(summary_buffer);
  if (failure) std::rethrow_exception(failure);
  if (python_error) throw std::move(*python_error);
  // Written as the command writes them: after the run, also when a limit
  // or an interrupt stopped it (what it proved).
  if (certificate_file) {
    if (certificate.is_null()) throw std::runtime_error("certificate: this task wrote no certificate");
    certificate_file->stage(certificate_bytes(certificate, req.certificate));
  }
  if (csv_file) csv_file->stage(csv);
  if (certificate_file) certificate_file->publish();
  if (csv_file) csv_file->publish();
  py::dict boxes = take_boxes(result);
  return {result.dump(), boxes, std::move(summary_text), interrupted};
}

// The command's `eval` at many points, in double precision (not proven),
// and optionally the certified verdict of each point's thin box.
py::dict eval_points(const PyScenario& p, const py::array_t<double, py::array::c_style | py::array::forcecast>& points,
                     bool certified, int threads) {
  const Scenario& s = *p.s;
  const int d = s.dimension;
  if (points.ndim() != 2 || points.shape(1) != d) {
    std::string shape = "(";
    for (py::ssize_t k = 0; k < points.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(points.shape(k));
    shape += points.ndim() == 1 ? ",)" : ")";
    throw py::value_error("points: expected an array of shape (n, " + std::to_string(d) + ") for " +
                          (d == 2 ? "the planar " + s.model->name() : s.model->name()) + ", got shape " + shape);
  }
  const auto n = static_cast<std::size_t>(points.shape(0));
  const Criteria criteria = scenarios::solver_criteria(s);
  const bool limits = criteria.joint_lo || criteria.joint_hi || criteria.passive_cos_min;
  const bool determinants = static_cast<bool>(s.machine.determinants);
  const auto sn = static_cast<py::ssize_t>(n);
  // Only the arrays the result holds: the kernel zeroes each fresh page
  // (8 bytes a point for each array), a fifth of eval's time
  // (docs/performance.md).
  const py::ssize_t none = 0;
  py::array_t<double> psi({sn, py::ssize_t{3}}), joints({sn, py::ssize_t{3}}), clearance({sn, py::ssize_t{3}});
  py::array_t<double> kappa(sn), lower(sn), upper(sn), margin(sn);
  py::array_t<double> joint_margin(limits ? sn : none), det_a(determinants ? sn : none), det_b(determinants ? sn : none);
  py::array_t<bool> in_cylinders(sn);
  py::array_t<signed char> verdict(certified ? sn : none);
  const double* in = points.data();
  double* psi_out = psi.mutable_data();
  double* joints_out = joints.mutable_data();
  double* clearance_out = clearance.mutable_data();
  double* kappa_out = kappa.mutable_data();
  double* lower_out = lower.mutable_data();
  double* upper_out = upper.mutable_data();
  double* margin_out = margin.mutable_data();
  double* joint_out = joint_margin.mutable_data();
  double* det_a_out = det_a.mutable_data();
  double* det_b_out = det_b.mutable_data();
  bool* in_out = in_cylinders.mutable_data();
  signed char* verdict_out = verdict.mutable_data();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto one = [&](std::size_t i, const Point& at, const PointMargins& m) {
    in_out[i] = m.in_cylinders;
    for (std::size_t q = 0; q < 3; ++q) clearance_out[3 * i + q] = m.clearance[q];
    margin_out[i] = m.margin();
    if (m.in_cylinders) {
      const Vec3<double> rho = s.model->joints(at);
      for (std::size_t q = 0; q < 3; ++q) {
        psi_out[3 * i + q] = m.psi[q];
        joints_out[3 * i + q] = rho[q];
      }
      kappa_out[i] = m.psi[2] / m.psi[0];
      lower_out[i] = m.lower;
      upper_out[i] = m.upper;
      if (limits) joint_out[i] = m.joints;
      if (determinants) {
        const std::optional<VelocityDeterminants> jac = s.machine.determinants(at);
        det_a_out[i] = jac ? jac->det_a : nan;
        det_b_out[i] = jac ? jac->det_b : nan;
      }
    } else {
      for (std::size_t q = 0; q < 3; ++q) psi_out[3 * i + q] = joints_out[3 * i + q] = nan;
      kappa_out[i] = lower_out[i] = upper_out[i] = nan;
      if (limits) joint_out[i] = nan;
      if (determinants) det_a_out[i] = det_b_out[i] = nan;
    }
    if (certified) {
      Box box{Interval(0.0), Interval(0.0), Interval(0.0)};
      for (int k = 0; k < d; ++k) box[static_cast<std::size_t>(k)] = Interval(at[static_cast<std::size_t>(k)]);
      const Verdict v = verify(*s.model, box, criteria);
      verdict_out[i] = v == Verdict::Inside ? 1 : v == Verdict::Outside ? -1 : 0;
    }
  };
  // Blocks of points through the batch point_margins (its eigenvalues in
  // one vectorised pass), then each point's other numbers.
  const auto block = [&](std::size_t first, std::size_t last) {
    constexpr std::size_t kBlock = 256;
    std::array<Point, kBlock> at;
    std::array<PointMargins, kBlock> m;
    for (std::size_t b = first; b < last; b += kBlock) {
      const std::size_t count = std::min(kBlock, last - b);
      for (std::size_t j = 0; j < count; ++j) {
        at[j] = Point{0.0, 0.0, 0.0};
        for (int k = 0; k < d; ++k) {
          at[j][static_cast<std::size_t>(k)] = in[(b + j) * static_cast<std::size_t>(d) + static_cast<std::size_t>(k)];
        }
      }
      point_margins(*s.model, std::span<const Point>(at.data(), count), criteria,
                    std::span<PointMargins>(m.data(), count));
      for (std::size_t j = 0; j < count; ++j) one(b + j, at[j], m[j]);
    }
  };
  {
    py::gil_scoped_release released;
    const auto loop = [&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024),
                        [&](const tbb::blocked_range<std::size_t>& r) { block(r.begin(), r.end()); });
    };
    if (threads > 0) {
      tbb::task_arena arena(threads);
      arena.execute(loop);
    } else {
      loop();
    }
  }
  py::dict out;
  out["psi"] = psi;
  out["kappa"] = kappa;
  out["joints"] = joints;
  out["clearance"] = clearance;
  out["in_cylinders"] = in_cylinders;
  out["margin_psi_min"] = lower;
  out["margin_psi_max"] = upper;
  out["margin"] = margin;
  if (limits) out["margin_joint_limits"] = joint_margin;
  if (determinants) {
    out["det_a"] = det_a;
    out["det_b"] = det_b;
  }
  if (certified) out["verdict"] = verdict;
  return out;
}

}  // namespace
}  // namespace dexcube::python

PYBIND11_MODULE(_core, m) {
  using namespace dexcube::python;
  namespace sc = dexcube::scenarios;
  m.doc() = "dexcube's C++ core; use the dexcube package, not this module.";
  g_scenario_error = PyErr_NewExceptionWithDoc(
      "dexcube.ScenarioError",
      "A scenario that cannot be used: the dexcube command's message (exit status 2 there), "
      "\"FILE: KEY: message\", with .file, .key and .message.",
      PyExc_ValueError, nullptr);
  m.attr("ScenarioError") = py::handle(g_scenario_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sc::ScenarioError& e) {
      py::object err = py::reinterpret_steal<py::object>(
          PyObject_CallFunction(g_scenario_error, "s", e.what()));
      if (!err) return;  // the call's own error is set
      err.attr("file") = e.file();
      err.attr("key") = e.key();
      err.attr("message") = e.message();
      PyErr_SetObject(g_scenario_error, err.ptr());
    }
  });

  py::class_<PyScenario>(m, "Scenario")
      .def_property_readonly("file", [](const PyScenario& p) { return p.s->file; })
      .def_property_readonly("dimension", [](const PyScenario& p) { return p.s->dimension; })
      .def_property_readonly("kind", [](const PyScenario& p) { return std::string(sc::to_string(p.s->task.kind)); })
      .def_property_readonly("description", [](const PyScenario& p) { return p.s->description; })
      .def_property_readonly("machine", [](const PyScenario& p) { return sc::machine_text(*p.s); })
      .def_property_readonly("source", [](const PyScenario& p) { return *p.s->source; })
      .def("scenario_json", [](const PyScenario& p) { return sc::scenario_json(*p.s).dump(); })
      .def("with_overrides", &with_overrides, py::arg("overrides"));

  py::class_<RunRequest>(m, "RunRequest")
      .def(py::init<>())
      .def_readwrite("task", &RunRequest::task)
      .def_readwrite("single", &RunRequest::single)
      .def_readwrite("boxes", &RunRequest::boxes)
      .def_readwrite("certificate", &RunRequest::certificate)
      .def_readwrite("csv", &RunRequest::csv)
      .def_readwrite("local", &RunRequest::local)
      .def_readwrite("sampling", &RunRequest::sampling)
      .def_readwrite("samples", &RunRequest::samples)
      .def_readwrite("pattern", &RunRequest::pattern);

  m.def("load_file", &load_file, py::arg("path"), py::arg("overrides"));
  m.def("load_text", &load_text, py::arg("text"), py::arg("name"), py::arg("overrides"));
  m.def("run", &run_task, py::arg("scenario"), py::arg("request"), py::arg("progress"));
  m.def("eval_points", &eval_points, py::arg("scenario"), py::arg("points"), py::arg("certified"),
        py::arg("threads"));
  m.def("version", [] { return std::string(sc::version()); });
}
