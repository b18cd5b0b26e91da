#pragma once
#include <string>

namespace stipple {

// The parameter model as JSON ("options", "filters", "styles", "methods": the shape of
// `stipple list --json`), served as GET /api/params: the page builds every control from it.
std::string previewControlsJson();

}  // namespace stipple
