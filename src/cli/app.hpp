#pragma once

namespace stipple {

// The whole command line; returns the process exit code.
int runCommandLine(int argc, char** argv);

}  // namespace stipple
