#pragma once

namespace stipple {

// What main() does, callable in-process (the tests run the command line this way):
// the libpng line filter on C stdio's stderr and the temporary-file cleanup on signals
// (both installed once per process), the command line, then the check that standard
// output arrived. Returns the exit code.
int runProgram(int argc, char** argv);

}  // namespace stipple
