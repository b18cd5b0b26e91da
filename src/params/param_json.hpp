#pragma once
// The parameter model as one JSON document (the shape of docs/options.md's
// "As JSON"): `stipple list --json`, and what the browser preview builds its
// controls from.
#include <string>
#include <vector>

#include "params/param.hpp"

namespace stipple {

// A filter, style or compare method: its name, one-line summary and parameters.
struct ParamSet {
  std::string name, summary;
  std::string stage;  // filters only: light, importance or either
  std::vector<Param> params;
};

struct ParamModel {
  std::string version;
  std::vector<Param> inputs;   // the main command's positional arguments
  std::vector<Param> options;  // the main command's
  std::vector<ParamSet> filters, styles, methods;
  std::vector<ParamSet> commands;  // each subcommand ("lut build", "lights", ...): its arguments and options
};

// The document of `model`: {"version", "inputs": [PARAM], "options": [PARAM], "filters": [...],
// "styles": [...], "methods": [...], "commands": [...]}, PARAM = {name, flags, type, default, min,
// max, scale, choices, onlyFor, positional, required, help}.
std::string parameterModelJson(const ParamModel& model);

// The tool's own model: every declaration of the main command, filters, styles, compare
// methods and subcommands. Defined with the catalogues it gathers, in src/cli/parameter_model.cpp.
ParamModel parameterModel();
std::string parameterModelJson();

}  // namespace stipple
