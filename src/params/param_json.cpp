#include "params/param_json.hpp"

#include <nlohmann/json.hpp>

namespace stipple {

namespace {

const char* typeName(ParamType type) {
  switch (type) {
    case ParamType::Integer: return "integer";
    case ParamType::Number: return "number";
    case ParamType::Choice: return "choice";
    case ParamType::Text: return "text";
    case ParamType::Flag: return "flag";
    case ParamType::Size: return "size";
    case ParamType::List: return "list";
  }
  return "text";
}

nlohmann::ordered_json paramJson(const Param& p) {
  nlohmann::ordered_json j;
  j["name"] = p.name;
  j["flags"] = p.flags;
  j["type"] = typeName(p.type);
  j["default"] = p.type == ParamType::Flag ? "" : p.defaultValue;  // a flag is off unless given
  if (p.type == ParamType::Integer || p.type == ParamType::Number) {
    j["min"] = p.min;
    j["max"] = p.max;
    j["scale"] = p.logScale ? "log" : "linear";
  }
  if (p.type == ParamType::Choice) j["choices"] = p.choices;
  j["onlyFor"] = p.onlyFor;
  j["positional"] = p.positional;
  j["required"] = p.required;
  j["help"] = p.help;
  return j;
}

nlohmann::ordered_json paramsJson(const std::vector<Param>& params) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Param& p : params) list.push_back(paramJson(p));
  return list;
}

nlohmann::ordered_json setsJson(const std::vector<ParamSet>& sets, bool withStage) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const ParamSet& s : sets) {
    nlohmann::ordered_json j;
    j["name"] = s.name;
    j["summary"] = s.summary;
    if (withStage) j["stage"] = s.stage;
    j["params"] = paramsJson(s.params);
    list.push_back(j);
  }
  return list;
}

}  // namespace

std::string parameterModelJson(const ParamModel& model) {
  nlohmann::ordered_json doc;
  doc["version"] = model.version;
  doc["inputs"] = paramsJson(model.inputs);
  doc["options"] = paramsJson(model.options);
  doc["filters"] = setsJson(model.filters, true);
  doc["styles"] = setsJson(model.styles, false);
  doc["methods"] = setsJson(model.methods, false);
  doc["commands"] = setsJson(model.commands, false);
  return doc.dump(2) + "\n";
}

}  // namespace stipple
