#pragma once
// The parts of the module `stipple`, one function each adds to it (docs/python.md).
#include <pybind11/pybind11.h>

#include <optional>
#include <string>

#include "core/correction_table.hpp"

namespace stipple::python {

namespace py = pybind11;

void addSampling(py::module_& module);  // sample, importance
void addDrawing(py::module_& module);   // draw
void addLights(py::module_& module);    // lights
void addMetrics(py::module_& module);   // metrics.rho, metrics.spectrum

// The relaxation table as the command line chooses it: "builtin" (the default),
// None (--no-lut) or a table file (--lut FILE), loaded into `loaded`.
const CorrectionTable* tableOf(const py::object& table, CorrectionTable& loaded);

// -j as the command line reads it: None or 0 is every core.
unsigned threadsOf(const std::optional<int>& threads);

// A number the user gave, checked as the command line checks its option:
// "n (--points): value 2e+08 not in range 0 to 100000000".
void checkRange(const std::string& name, double value, double low, double high);

}  // namespace stipple::python
