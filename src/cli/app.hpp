#pragma once
#include <string>
#include <vector>

#include "cli/lut_command.hpp"
#include "pipeline/stipple_job.hpp"

namespace stipple {

// The whole command line; returns the process exit code.
int runCommandLine(int argc, char** argv);

// The main command's options as `stipple ARGUMENTS` reads them, for the preview,
// which runs the same job in-process. Not copyable: job.correction points into table.
struct StippleArguments {
  StippleArguments() = default;
  StippleArguments(const StippleArguments&) = delete;
  StippleArguments& operator=(const StippleArguments&) = delete;
  std::vector<std::string> inputs;
  std::string output;
  unsigned threads = 0;       // -j; 0: every core
  bool batchOptions = false;  // -r, --shard or --skip-existing
  CorrectionTableChoice table;
  StippleJob job;
};

// Parses `arguments` (without the program name) with the main command's options and
// builds its job. Throws CLI::ParseError or UserError, as the command line would.
void parseStippleArguments(const std::vector<std::string>& arguments, StippleArguments& parsed);

// The line the command line prints for `error` (without "stipple: "): the names in
// `arguments` escaped, "(see 'stipple --help')" after an option error.
std::string commandLineMessage(const std::exception& error, const std::vector<std::string>& arguments);

}  // namespace stipple
