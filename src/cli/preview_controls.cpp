#include "cli/preview_controls.hpp"

#include <nlohmann/json.hpp>

#include "compare/compare_methods.hpp"
#include "filters/filter.hpp"
#include "pipeline/stipple_job.hpp"
#include "styles/style.hpp"
#include "util/error.hpp"

namespace stipple {

// A stand-in built from today's tables (FilterInfo, StyleInfo) and the main command's
// options the preview shows; replaced at merge by parameterModelJson() (src/params),
// which emits the same shape from the one set of declarations.
std::string previewControlsJson() {
  using nlohmann::json;
  const auto number = [](const char* name, std::vector<std::string> flags, const char* type, std::string defaultValue,
                         double min, double max, const char* scale, const char* help) {
    return json{{"name", name}, {"flags", flags}, {"type", type}, {"default", defaultValue}, {"min", min},
                {"max", max}, {"scale", scale}, {"onlyFor", ""}, {"help", help}};
  };
  const auto other = [](const char* name, std::vector<std::string> flags, const char* type, std::string defaultValue,
                        std::vector<std::string> choices, const char* help) {
    json p{{"name", name}, {"flags", flags}, {"type", type}, {"default", defaultValue}, {"onlyFor", ""}, {"help", help}};
    if (!choices.empty()) p["choices"] = choices;
    return p;
  };
  std::vector<std::string> styleNames;
  for (const StyleInfo& s : styleCatalogue()) styleNames.push_back(s.name);
  json doc{{"version", STIPPLE_VERSION}};
  doc["options"] = json::array({
      number("points", {"-n", "--points"}, "integer", std::to_string(kDefaultPoints), 0, double(kMaxPoints), "log",
             "Exactly this many points"),
      other("style", {"--style"}, "choice", "dots", styleNames, "Drawing style"),
      other("style-opt", {"--style-opt"}, "list", "", {}, "Style option KEY=VALUE, repeatable"),
      other("filter", {"--filter"}, "list", "", {}, "Importance filter NAME[=ARGS], repeatable, applied in order"),
      other("no-lut", {"--no-lut"}, "flag", "", {}, "Raw samples: no relaxation table"),
      number("relax", {"--relax"}, "integer", std::to_string(kDefaultRelaxIterations), 0, 1000, "linear",
             "Iterations of fast weighted Lloyd relaxation after the table"),
      number("relax-step", {"--relax-step"}, "number", shortNumber(kDefaultRelaxStep), 1, 1.9, "linear",
             "Step factor W of the relaxation: 1 = plain Lloyd, up to 1.9 over-relaxes"),
      other("color", {"--color"}, "choice", "luminance", {"luminance", "rgb", "cmyk"},
            "luminance, rgb (cyan/magenta/yellow layers) or cmyk"),
      other("tone", {"--tone"}, "choice", "linear", {"linear", "perceptual"},
            "linear: darkness = 1 - linear light; perceptual: 1 - the sRGB value"),
      other("invert", {"--invert"}, "flag", "", {}, "White dots on black"),
      other("page", {"--page"}, "size", "", {}, "Sheet size: A2..A6, letter, legal, tabloid, NAME-landscape, or WxH"),
      other("margin", {"--margin"}, "size", "", {}, "Blank border with a unit (default 10mm with --page)"),
      other("width", {"--width"}, "size", "", {}, "Drawing width with a unit: 200mm, 8in, 600px"),
  });
  doc["filters"] = json::array();
  for (const FilterInfo& f : filterCatalogue()) {
    json params = json::array();
    for (const FilterParam& p : f.params) {
      if (!p.choices.empty()) {
        json c{{"name", p.name}, {"flags", json::array()}, {"type", "choice"},
               {"default", p.choices[static_cast<size_t>(p.defaultValue)]}, {"choices", p.choices},
               {"onlyFor", p.onlyFor}, {"help", p.help}};
        params.push_back(c);
      } else {
        params.push_back({{"name", p.name}, {"flags", json::array()}, {"type", p.integer ? "integer" : "number"},
                          {"default", shortNumber(p.defaultValue)}, {"min", p.min}, {"max", p.max},
                          {"scale", "linear"}, {"onlyFor", p.onlyFor}, {"help", p.help}});
      }
    }
    const char* stage = f.stage == FilterStage::Light ? "light" : f.stage == FilterStage::Importance ? "importance" : "either";
    doc["filters"].push_back({{"name", f.name}, {"summary", f.summary}, {"stage", stage}, {"params", params}});
  }
  doc["styles"] = json::array();
  for (const StyleInfo& s : styleCatalogue()) {
    json params = json::array();
    for (const ParamSpec& p : s.params) {
      json j{{"name", p.name}, {"flags", json::array()}, {"default", p.defaultValue}, {"onlyFor", ""}, {"help", p.help}};
      if (p.kind == ParamKind::Number) {
        j["type"] = "number";
        j["min"] = p.min;
        j["max"] = p.max;
        j["scale"] = "linear";
      } else if (!p.choices.empty()) {
        j["type"] = "choice";
        j["choices"] = p.choices;
      } else {
        j["type"] = "text";
      }
      params.push_back(j);
    }
    doc["styles"].push_back({{"name", s.name}, {"summary", s.summary}, {"params", params}});
  }
  doc["methods"] = json::array();
  for (const MethodSummary& m : compareMethodCatalogue())
    doc["methods"].push_back({{"name", m.name}, {"summary", m.summary}, {"params", json::array()}});
  return doc.dump();
}

}  // namespace stipple
