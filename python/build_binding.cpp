// topomap.build(sequence_dir, out_dir, config=None, progress=None, poses=None): mapping::build_sequence,
// the work of `topomap build`, with the GIL released while frames run. The progress callable is called
// with the GIL held; an exception it raises, or a KeyboardInterrupt (Ctrl-C) arriving during the run,
// stops the build at the next frame like a signal stops the program (the map of the frames processed is
// written when it has a polytope), and is then raised again. Errors keep the program's messages.
#include <optional>

#include "mapping/pipeline/build_sequence.hpp"
#include "python/bindings.hpp"

namespace topomap::python {

namespace {

std::string path_text(const py::handle& value) {
  // str or bytes or any os.PathLike; another type is os.fspath's TypeError.
  return py::module_::import("os").attr("fspath")(value).cast<std::string>();
}

py::dict progress_dict(const mapping::BuildProgress& p) {
  py::dict d;
  d["frames_done"] = p.frames_done;
  d["frames_total"] = p.frames_total ? py::cast(*p.frames_total) : py::none();
  d["frames_used"] = p.frames_used;
  d["keyframes"] = p.keyframes;
  d["polytopes"] = p.polytopes;
  d["loops"] = p.loops;
  d["elapsed_s"] = p.elapsed_s;
  d["finished"] = p.finished;
  return d;
}

py::object build(const py::object& sequence_dir, const py::object& out_dir, const py::object& config,
                 const py::object& progress, const py::object& poses) {
  mapping::SequenceBuild request;
  request.sequence = path_text(sequence_dir);
  request.out = path_text(out_dir);
  if (!config.is_none()) request.config_path = path_text(config);
  if (!poses.is_none()) request.poses = path_text(poses);
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error("progress must be callable (it receives a dict), not " +
                         py::str(py::type::handle_of(progress)).cast<std::string>());

  // The first Python exception of the run (from the callback, or a signal's KeyboardInterrupt); declared
  // before the GIL is released so that it is destroyed with the GIL held.
  std::optional<py::error_already_set> raised;
  mapping::SequenceCallbacks callbacks;
  callbacks.frames.stop = [&raised] {
    py::gil_scoped_acquire locked;
    // Python's own SIGINT handler only sets a flag; this runs it (main thread) and fetches the
    // KeyboardInterrupt it raises.
    if (!raised && PyErr_CheckSignals() != 0) raised.emplace();
    return raised.has_value();
  };
  if (!progress.is_none()) {
    callbacks.frames.progress = [&raised, &progress](const mapping::BuildProgress& p) {
      py::gil_scoped_acquire locked;
      if (raised) return;
      try {
        progress(progress_dict(p));
      } catch (py::error_already_set& e) {
        raised.emplace(std::move(e));  // the run stops at the next frame (stop above)
      }
    };
  }
  mapping::SequenceResult result;
  {
    py::gil_scoped_release unlocked;
    result = mapping::build_sequence(request, callbacks);
  }
  if (raised) throw std::move(*raised);
  if (!result.written) throw std::runtime_error("the build was stopped before its first polytope");
  return py::module_::import("json").attr("loads")(result.metrics_json);
}

}  // namespace

void bind_build(py::module_& m) {
  m.def(
      "build", &build, py::arg("sequence_dir"), py::arg("out_dir"), py::arg("config") = py::none(),
      py::arg("progress") = py::none(), py::arg("poses") = py::none(),
      R"(Builds the map of a KITTI-format sequence folder into out_dir, as `topomap build` does: map.topomap,
the four trajectories, config.yaml and metrics.json. config: a YAML file (docs/config.md) or None for the
defaults; poses: a KITTI poses file to use as odometry (the folder's poses.txt is then the ground truth).
progress(dict) is called after every frame that reached the map (frames_done, frames_total, frames_used,
keyframes, polytopes, loops, elapsed_s, finished). Returns the content of metrics.json as a dict.
An exception raised by progress, or Ctrl-C, stops the build at the next frame (the map of the frames
processed is written, metrics["interrupted"] is true) and is raised again.)");
}

}  // namespace topomap::python
