// import stipple: the module, its exception, and the helpers its parts share.
#include <pybind11/pybind11.h>

#include <cmath>

#include "arrays.hpp"
#include "bindings.hpp"
#include "cli/lut_command.hpp"
#include "pipeline/stipple_job.hpp"
#include "util/error.hpp"

namespace stipple::python {

const CorrectionTable* tableOf(const py::object& table, CorrectionTable& loaded) {
  if (table.is_none()) return nullptr;
  if (!py::isinstance<py::str>(table)) throw py::type_error("table: want \"builtin\", None or a table file's path");
  const std::string spec = table.cast<std::string>();
  if (spec == "builtin") return &defaultCorrectionTable();
  loaded = loadCorrectionTable(spec);
  return &loaded;
}

unsigned threadsOf(const std::optional<int>& threads) {
  if (!threads || *threads == 0) return defaultThreadCount();
  checkRange("threads (-j)", *threads, 1, 1024);
  return static_cast<unsigned>(*threads);
}

namespace {

// Whole numbers in full, as the command line prints a count ("100000000", not "1e+08").
std::string numberText(double value) {
  if (std::abs(value) < 1e15 && value == std::floor(value)) return std::to_string(static_cast<long long>(value));
  return shortNumber(value);
}

}  // namespace

void checkRange(const std::string& name, double value, double low, double high) {
  if (!(value >= low && value <= high))
    throw UserError(name + ": value " + numberText(value) + " not in range " + numberText(low) + " to " +
                    numberText(high));
}

}  // namespace stipple::python

PYBIND11_MODULE(stipple, m) {
  namespace sp = stipple::python;
  namespace py = pybind11;
  m.doc() = "Penrose-tiling hierarchical importance sampling (Ostromoukhov, Donohue and Jodoin 2004) "
            "on NumPy arrays: the library of the stipple command line (docs/python.md).";
  // The command line's one-line messages (bad files, options, arrays) as stipple.Error, a ValueError.
  py::register_exception<stipple::UserError>(m, "Error", PyExc_ValueError);
  sp::addSampling(m);
  sp::addDrawing(m);
  sp::addLights(m);
  sp::addMetrics(m);
  m.def("_last_sampled_pointer", [] { return reinterpret_cast<uintptr_t>(sp::lastSampledData()); },
        "The address of the map the sampler read last: tests compare it with the input's, to see no copy was made.");
  m.def("_last_core_seconds", &sp::lastCoreSeconds, "Seconds the library spent in the last sample() call.");
  m.attr("default_points") = stipple::kDefaultPoints;
  m.attr("default_relax") = stipple::kDefaultRelaxIterations;
}
