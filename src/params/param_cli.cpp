#include "params/param_cli.hpp"

#include "params/param_text.hpp"

namespace stipple {

namespace {

std::string spellings(const Param& p) {
  std::string names;
  for (const std::string& flag : p.flags) names += (names.empty() ? "" : ",") + flag;
  return names;
}

// The type column of --help, as CLI11 writes its own ("UINT:UINT in [0 - 1000]").
std::string typeName(const Param& p) {
  const auto bound = [](double v) { return boundText(v); };
  switch (p.type) {
    case ParamType::Integer: {
      const std::string base = p.min >= 0 ? "UINT" : "INT";
      return base + ":" + base + " in " + (p.aboveMin ? "(" : "[") + bound(p.min) + " - " + bound(p.max) + "]";
    }
    case ParamType::Number:
      return std::string("FLOAT:FLOAT in ") + (p.aboveMin ? "(" : "[") + bound(p.min) + " - " + bound(p.max) + "]";
    case ParamType::Choice: {
      std::string set;
      for (const std::string& c : p.choices) set += (set.empty() ? "" : ",") + c;
      return "TEXT:{" + set + "}";
    }
    case ParamType::Size: return "LENGTH";
    default: return "TEXT";
  }
}

// The model's check, worded for CLI11, which puts the option's name in front.
CLI::Validator modelCheck(const Param& p) {
  return CLI::Validator(
      [p](std::string& text) {
        if (p.type == ParamType::Size) return std::string();  // checked with the dpi (ParamValues::set)
        const std::string problem = valueProblem(p, text);
        return problem.empty() ? std::string() : "'" + text + "' " + problem;
      },
      "", "");
}

}  // namespace

CLI::Option* addParamOption(CLI::App& app, const Param& p, std::function<void(const std::string&)> store) {
  CLI::Option* option = nullptr;
  if (p.type == ParamType::Flag) {
    option = app.add_flag_function(spellings(p), [store](std::int64_t count) { store(std::to_string(count)); }, p.help);
  } else if (p.type == ParamType::List) {
    option = app.add_option_function<std::vector<std::string>>(
        spellings(p), [store](const std::vector<std::string>& items) {
          for (const std::string& item : items) store(item);
        }, p.help);
    if (!p.defaultValue.empty()) option->default_str(p.defaultValue);
    if (p.commaSeparated) option->delimiter(',');
  } else {
    option = app.add_option_function<std::string>(spellings(p), store, p.help);
    option->type_name(typeName(p));
    if (!p.defaultValue.empty()) option->default_str(p.defaultValue);
  }
  option->check(modelCheck(p));
  if (!p.group.empty()) option->group(p.group);
  if (p.required) option->required();
  return option;
}

void addParamOptions(CLI::App& app, ParamValues& values) {
  for (const Param& p : values.params())
    addParamOption(app, p, [&values, name = p.name](const std::string& text) { values.set(name, text); });
  for (const Param& p : values.params())
    if (!p.excludes.empty()) app.get_option(p.flags.back())->excludes(app.get_option("--" + p.excludes));
}

}  // namespace stipple
