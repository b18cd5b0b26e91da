#pragma once
// Parameters bound to the members of a settings struct (the lut's learning and
// refinement settings): the struct keeps the defaults, the declaration names,
// ranges and help, and the same table sets the members from the command line and
// describes them in a table's provenance. Standard library only.
#include <string>
#include <variant>
#include <vector>

#include "params/param.hpp"
#include "util/error.hpp"

namespace stipple {

template <class Settings>
struct SettingParam {
  Param param;
  std::variant<int Settings::*, double Settings::*> member;
  bool recorded = true;  // part of the description (not threads: the result does not depend on them)
};

template <class Settings>
std::vector<Param> settingParams(const std::vector<SettingParam<Settings>>& table) {
  std::vector<Param> params;
  for (const SettingParam<Settings>& s : table) params.push_back(s.param);
  return params;
}

// Sets the member from a value the model's parser has checked.
template <class Settings>
void assignSetting(Settings& settings, const SettingParam<Settings>& s, const std::string& text) {
  const ParamValue parsed = parseValue(s.param, text, s.param.name);
  const double value = s.param.type == ParamType::Choice ? std::stod(parsed.text) : parsed.number;  // "6" of {2, 4, 6}
  std::visit([&](auto member) { settings.*member = static_cast<std::decay_t<decltype(settings.*member)>>(value); },
             s.member);
}

// "prefix-name=value ..." of the recorded members, in the table's order.
template <class Settings>
std::string describeSettings(const Settings& settings, const std::vector<SettingParam<Settings>>& table,
                             const std::string& prefix = {}) {
  std::string text;
  for (const SettingParam<Settings>& s : table) {
    if (!s.recorded) continue;
    const std::string value = std::visit([&](auto member) { return shortNumber(settings.*member); }, s.member);
    text += (text.empty() ? "" : " ") + prefix + s.param.name + "=" + value;
  }
  return text;
}

}  // namespace stipple
