#include "cli/program.hpp"

int main(int argc, char** argv) { return stipple::runProgram(argc, argv); }
