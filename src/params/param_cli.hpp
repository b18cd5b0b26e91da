#pragma once
// Command-line options from parameter declarations (params/param.hpp): one loop
// registers them with CLI11, each checked by the model's parser, so that the option,
// its --help line and its check cannot drift apart. CLI11 only (header-only).
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "params/param.hpp"

namespace stipple {

// One declared option (its flags, help, group, type name, range or choices and default
// shown in --help); `store` receives each value once the model's check has passed.
CLI::Option* addParamOption(CLI::App& app, const Param& p, std::function<void(const std::string&)> store);

// Every declaration of `values` as an option writing into it (`values` must outlive the
// parse), with the exclusions they declare.
void addParamOptions(CLI::App& app, ParamValues& values);

}  // namespace stipple
