#include "cli/app.hpp"

int main(int argc, char** argv) { return stipple::runCommandLine(argc, argv); }
