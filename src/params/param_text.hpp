#pragma once
// The printer's number format for range bounds (params/param.cpp), shared with the
// --help type column (params/param_cli.cpp).
#include <string>

namespace stipple {

// Six significant digits, as the listings always showed them: "100000", "1e+06".
std::string boundText(double bound);

}  // namespace stipple
