#pragma once
// `stipple list`: the filters, styles, compare methods and options, as plain text,
// as the Markdown of the docs (--markdown) or as the parameter model's JSON (--json).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "params/param.hpp"

namespace stipple {

void registerListCommand(CLI::App& app);

// Its topic (by position), --markdown and --json, declared once.
std::vector<Param> listParams();
inline constexpr const char* kListSummary = "List the filters, drawing styles, comparison methods and options";

// A generated part of a file in docs/: the text between two marker lines.
struct DocSection {
  std::string file;  // relative to the source tree
  std::string begin, end;
  std::string text;
};
// Every generated docs section (docs/filters.md, docs/styles.md, docs/options.md).
std::vector<DocSection> generatedDocSections();

}  // namespace stipple
