// The `fleet` Python module: a thin layer over Fleet's C++ API (the code paths of the `fleet`
// binary): load_world, run, plan. See README "Python".

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "fleet/core/diagnostic.hpp"
#include "fleet/planning/grid_planner.hpp"
#include "fleet/render/image.hpp"
#include "fleet/sim/run_outputs.hpp"
#include "fleet/sim/run_world.hpp"
#include "fleet/views/frame_module_loader.hpp"
#include "fleet/world/movingai.hpp"
#include "fleet/world/world_loader.hpp"
#include "fleet/world/world_overrides.hpp"

namespace py = pybind11;

namespace fleet::python {
namespace {

/// A loaded, validated world (immutable; shared by the runs made from it).
struct World {
  std::shared_ptr<const WorldSpec> spec;
};

/// One trace row as NumPy sees it (a structured dtype with these fields).
struct TraceRecord {
  double t;
  std::int32_t robot;
  double x;
  double y;
  double vx;
  double vy;
  std::int8_t mode;
};

using TraceRows = std::vector<TraceRecord>;

/// Trace buffers kept for the next runs. A run's trace is megabytes (the warehouse: 91k rows,
/// 5 MB) and first-touch pages are slow here; in Python threads glibc's per-thread arenas
/// return freed memory to the kernel at once, so each run faulted its trace in afresh (3/4 of
/// a threaded run's page faults). The buffer of a trace array NumPy frees comes back here
/// (at most kKept buffers, kKeptBytes in all) and the next run fills it.
class TracePool {
 public:
  /// An empty buffer, the largest kept one if any.
  TraceRows take() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (kept_.empty()) return {};
    auto largest = std::max_element(kept_.begin(), kept_.end(), [](const auto& a, const auto& b) {
      return a.capacity() < b.capacity();
    });
    TraceRows rows = std::move(*largest);
    kept_.erase(largest);
    bytes_ -= rows.capacity() * sizeof(TraceRecord);
    rows.clear();
    return rows;
  }
  /// Keeps `rows`' memory for a later run, or frees it when the pool is full.
  void give(TraceRows&& rows) {
    const std::size_t bytes = rows.capacity() * sizeof(TraceRecord);
    std::lock_guard<std::mutex> lock(mutex_);
    if (kept_.size() >= kKept || bytes_ + bytes > kKeptBytes) return;  // freed by the caller
    bytes_ += bytes;
    kept_.push_back(std::move(rows));
  }

 private:
  static constexpr std::size_t kKept = 8;                // four threads' runs, twice over
  static constexpr std::size_t kKeptBytes = 256u << 20;  // bytes
  std::mutex mutex_;
  std::vector<TraceRows> kept_;
  std::size_t bytes_ = 0;
};

TracePool& tracePool() {
  static TracePool* pool = new TracePool;  // never destroyed: arrays may outlive the module
  return *pool;
}

/// Collects the trace in memory while the simulation runs (the CLI streams it to trace.csv),
/// in a buffer from the pool.
class TraceCollector : public TraceSink {
 public:
  explicit TraceCollector(const WorldSpec& world) : rows(tracePool().take()) {
    // a first guess of the rows (one per robot per step, up to 4096 steps) saves the copies
    // of growing from nothing
    const double steps = std::min(4096.0, world.sim.maxTime / world.sim.dt + 1.0);
    rows.reserve(std::max(rows.capacity(), world.robots.size() * static_cast<std::size_t>(steps)));
  }
  void row(const TraceRow& r) override {
    TraceRecord rec{};
    rec.t = r.time;
    rec.robot = static_cast<std::int32_t>(r.robot);
    rec.x = r.position.x();
    rec.y = r.position.y();
    rec.vx = r.velocity.x();
    rec.vy = r.velocity.y();
    rec.mode = static_cast<std::int8_t>(r.mode);
    rows.push_back(rec);
  }
  TraceRows rows;
};

py::object worldErrorType;  // fleet.WorldError, created at import
std::string moduleDir;      // this module's directory (absolute), found at import

// where the GL module libfleet_gl.so may be: beside this module, in the build tree's top
// directory (build/python/..), and where `cmake --install` puts it relative to this module
FrameModuleSearch glModuleSearch() {
  FrameModuleSearch search;
  search.withoutFrames = "call fleet.run without frames_dir";
  if (!moduleDir.empty())
    search.dirs = {moduleDir, moduleDir + "/..", moduleDir + "/" + FLEET_GL_MODULE_FROM_PYTHON};
  return search;
}

// an override value as YAML scalar text: Python's bool, int, float and str
std::string scalarText(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value))
    return py::str(py::repr(value)).cast<std::string>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  throw py::type_error("overrides: a value must be a bool, int, float or str, got " +
                       py::str(py::type::of(value).attr("__name__")).cast<std::string>());
}

// a path names a file; text with a newline or a YAML flow map is a world itself
bool looksLikeText(const std::string& s) {
  return s.find('\n') != std::string::npos || s.find('{') != std::string::npos ||
         (s.find(": ") != std::string::npos && !std::filesystem::exists(s));
}

World loadWorldPy(const std::string& pathOrText, const std::optional<py::dict>& overrides) {
  std::vector<WorldOverride> list;
  if (overrides)
    for (const auto& [key, value] : *overrides)
      list.push_back({py::str(key).cast<std::string>(), scalarText(value)});
  WorldLoadOptions options;
  options.readHeightmap = readGrayPng;
  const bool text = looksLikeText(pathOrText);
  const std::string name = text ? "<string>" : pathOrText;
  WorldSpec spec;
  if (!text && list.empty()) {
    spec = loadWorld(pathOrText, options);
  } else {
    const std::string yaml = text ? pathOrText : readWorldText(pathOrText);
    spec = list.empty() ? parseWorld(yaml, name, options)
                        : parseWorldWithOverrides(yaml, name, list, options);
  }
  return World{std::make_shared<const WorldSpec>(std::move(spec))};
}

py::object jsonLoads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

// the rows as a NumPy array that owns them; its buffer goes back to the pool when NumPy frees it
py::array traceArray(TraceRows rows) {
  auto* owned = new TraceRows(std::move(rows));
  py::capsule free(owned, [](void* p) {
    auto* buffer = static_cast<TraceRows*>(p);
    tracePool().give(std::move(*buffer));
    delete buffer;
  });
  return py::array_t<TraceRecord>({static_cast<py::ssize_t>(owned->size())},
                                  {static_cast<py::ssize_t>(sizeof(TraceRecord))}, owned->data(),
                                  free);
}

py::object runPy(const World& world, const std::optional<std::string>& framesDir,
                 const std::optional<unsigned>& threads) {
  if (threads && *threads == 0) throw py::value_error("threads: must be >= 1");
  TraceCollector trace(*world.spec);
  std::string summary;
  {
    py::gil_scoped_release unlocked;  // runs in other Python threads overlap this one
    RunWorldOptions how;              // the loop of `fleet run` (fleet/sim/run_world.hpp)
    how.workerThreads = threads ? *threads : defaultWorkerThreads();
    how.trace = &trace;
    if (framesDir) {
      FrameOptions options;
      options.width = world.spec->render.width;
      options.height = world.spec->render.height;
      options.view = world.spec->render.view == "top" ? SceneCamera::Kind::Top
                                                      : SceneCamera::Kind::Perspective;
      options.fps = world.spec->render.fps;
      options.dir = *framesDir;
      // the GL module (and OSMesa with it) is opened on first use; it creates the directory
      how.openFrames = [options](const Simulation& sim) {
        return openFrameModule(sim, options, glModuleSearch());
      };
    }
    summary = summaryJson(runWorld(*world.spec, how).summary);
  }
  py::list names;
  for (const RobotSpec& r : world.spec->robots) names.append(r.name);
  py::object result = py::module_::import("types").attr("SimpleNamespace")();
  result.attr("summary") = jsonLoads(summary);
  result.attr("trace") = traceArray(std::move(trace.rows));
  result.attr("robots") = names;
  return result;
}

py::object pathList(const std::vector<Cell>& path, std::optional<int> flipHeight) {
  py::list out;
  for (Cell c : path) {
    const Cell u = flipHeight ? toMovingAi(c, *flipHeight) : c;
    out.append(py::make_tuple(u.x, u.y));
  }
  return out;
}

// start and goal are Fleet cells (y up) for a World, MovingAI cells (y down) for a .map path
py::object planPy(const py::object& mapOrWorld, std::pair<int, int> start,
                  std::pair<int, int> goal) {
  std::optional<GridGraph> graph;
  std::optional<int> flip;
  std::string where;
  if (py::isinstance<World>(mapOrWorld)) {
    const WorldSpec& w = *mapOrWorld.cast<const World&>().spec;
    graph.emplace(w.blocked, w.elevation, w.cellSize, w.weights);
    where = "world " + w.name;
  } else {
    const std::string path = py::str(mapOrWorld).cast<std::string>();
    const MovingAiMap map = loadMovingAiMap(path);
    flip = map.blocked.height();
    graph.emplace(map.blocked, Grid<double>{}, 1.0, GridWeights{});
    where = path;
  }
  const auto cell = [&](std::pair<int, int> p, const char* what) {
    const Cell c = flip ? fromMovingAi(p.first, p.second, *flip) : Cell{p.first, p.second};
    const std::string text = "(" + std::to_string(p.first) + "," + std::to_string(p.second) + ")";
    if (!graph->contains(c))
      throw py::value_error(std::string(what) + ": " + text + " is outside " + where);
    if (graph->isBlocked(c))
      throw py::value_error(std::string(what) + ": " + text + " is blocked in " + where);
    return c;
  };
  const Cell s = cell(start, "start");
  const Cell g = cell(goal, "goal");
  GridPlan plan;
  {
    py::gil_scoped_release unlocked;
    GridPlanner planner(*graph, g);
    plan = planner.plan(s);
  }
  py::object result = py::module_::import("types").attr("SimpleNamespace")();
  result.attr("status") = toString(plan.status);
  result.attr("cost") = plan.cost;
  result.attr("expansions") = plan.expansions;
  result.attr("path") = pathList(plan.path, flip);
  return result;
}

}  // namespace
}  // namespace fleet::python

PYBIND11_MODULE(fleet, m) {
  using namespace fleet::python;
  m.doc() = "Fleet: plan and simulate teams of cube robots (load_world, run, plan)";
  m.attr("__version__") = FLEET_VERSION;
  moduleDir = fleet::directoryOfObject(reinterpret_cast<const void*>(&glModuleSearch));
  PYBIND11_NUMPY_DTYPE(TraceRecord, t, robot, x, y, vx, vy, mode);
  py::list modes;
  for (int k = 0; k <= static_cast<int>(fleet::RobotMode::Trapped); ++k)
    modes.append(fleet::toString(static_cast<fleet::RobotMode>(k)));
  m.attr("MODES") = py::tuple(modes);

  worldErrorType = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "fleet.WorldError", "A world that fails validation: file, line, column, field, message",
      PyExc_ValueError, nullptr));
  m.attr("WorldError") = worldErrorType;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const fleet::InputError& e) {
      const fleet::Diagnostic& d = e.diagnostic();
      py::object error = worldErrorType(d.format());
      error.attr("file") = d.where.file;
      error.attr("line") = d.where.line;
      error.attr("column") = d.where.column;
      error.attr("field") = d.field;
      error.attr("message") = d.message;
      PyErr_SetObject(worldErrorType.ptr(), error.ptr());
    }
  });

  py::class_<World>(m, "World", "A loaded, validated world")
      .def_property_readonly("name", [](const World& w) { return w.spec->name; })
      .def_property_readonly("width", [](const World& w) { return w.spec->width(); })
      .def_property_readonly("height", [](const World& w) { return w.spec->height(); })
      .def_property_readonly("robots",
                             [](const World& w) {
                               std::vector<std::string> names;
                               for (const auto& r : w.spec->robots) names.push_back(r.name);
                               return names;
                             })
      .def("__repr__", [](const World& w) {
        return "<fleet.World " + w.spec->name + ": " + std::to_string(w.spec->width()) + "x" +
               std::to_string(w.spec->height()) + ", " + std::to_string(w.spec->robots.size()) +
               " robots>";
      });

  m.def("load_world", &loadWorldPy, py::arg("path_or_yaml_text"), py::arg("overrides") = py::none(),
        "Load and validate a world file (or YAML text); overrides set dotted keys as "
        "`fleet sweep --param` does, e.g. {\"coordination.idle\": 2.0}. Raises fleet.WorldError.");
  m.def("run", &runPy, py::arg("world"), py::arg("frames_dir") = py::none(),
        py::arg("threads") = py::none(),
        "Simulate a world; returns .summary (summary.json as a dict), .trace (a NumPy structured "
        "array t, robot, x, y, vx, vy, mode; robot indexes .robots, mode indexes fleet.MODES) "
        "and .robots. frames_dir renders PNG frames there. The GIL is released while it runs.");
  m.def("plan", &planPy, py::arg("map_or_world"), py::arg("start"), py::arg("goal"),
        "One D* query: on a World (cells y up) or a MovingAI .map path (cells as in the file, y "
        "down); returns .status, .cost, .expansions, .path");
}
