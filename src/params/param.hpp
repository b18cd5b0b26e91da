#pragma once
// One model of a parameter, for every place a user sets one: the main command's
// options, the lut and compare options, filter arguments and style options. Each is
// declared once as a Param; the parser and checks below, the command-line options
// (params/param_cli.hpp), --help, `stipple list` (plain, Markdown, JSON) and the docs
// all read that declaration. Standard library only.
#include <string>
#include <string_view>
#include <vector>

namespace stipple {

enum class ParamType { Integer, Number, Choice, Text, Flag, Size, List };

struct Param {
  std::string name;          // the key as typed: filter argument, style option, an option's long name
  ParamType type = ParamType::Number;
  std::string defaultValue;  // as the user would type it; "" = not set
  double min = 0, max = 0;   // Integer and Number: the inclusive range
  bool aboveMin = false;     // the range excludes min: (min, max]
  bool logScale = false;     // a hint for sliders: the range spans decades
  std::vector<std::string> choices;  // Choice: the allowed values
  std::string onlyFor;       // non-empty: only valid with this variant (another parameter's choice)
  std::string help;          // one line
  std::vector<std::string> flags;  // command-line spellings ("-n", "--points"); options only
  std::string group;         // the --help section of an option
  std::string excludes;      // an option that cannot be given with this one
  bool shared = false;       // a style option every style takes (listed once)
  bool required = false;     // an option that must be given
  bool wholeItems = false;   // List: every item a whole number in [min, max]
  bool wholeDrawing = false; // a style option that needs every mark at once (not band by band)
  bool positional = false;   // a command's argument given by its place, not by a flag
  bool existingFile = false; // Text, List: each value names a file that exists
  bool commaSeparated = false;  // List: one value may hold several items, a,b,c

  // Refinements of a declaration, chained: numberParam(...).spelled({"--dpi"}).inGroup("Output").
  Param& spelled(std::vector<std::string> spellings);
  Param& inGroup(std::string section);
  Param& only(std::string variant);
  Param& logarithmic();
  Param& exclusiveMin();
  Param& notSet();  // no default: the code decides (crop's width: the rest of the image)
  Param& excluding(std::string other);
  Param& mandatory();
  Param& eachWhole(double min, double max);  // a List's items: whole numbers in [min, max]
  Param& needsWholeDrawing();
  Param& byPosition();       // a positional argument (its one spelling is its name)
  Param& mustExist();        // a file that must exist
  Param& splitAtCommas();    // a List given as a,b,c as well as item by item
};

Param integerParam(std::string name, std::string help, double defaultValue, double min, double max);
Param numberParam(std::string name, std::string help, double defaultValue, double min, double max,
                  std::string onlyFor = {});
// The default is the first choice unless given.
Param choiceParam(std::string name, std::string help, std::vector<std::string> choices, std::string defaultValue = {});
Param textParam(std::string name, std::string help, std::string defaultValue = {});
Param flagParam(std::string name, std::string help);
// A length with a unit: 200mm, 8in, 20cm, 612pt, 600px (util/units.hpp converts it).
Param sizeParam(std::string name, std::string help, std::string defaultValue = {});
// Repeatable; each item is text. `defaultItems`, comma-separated, are the value until
// the user gives the first item.
Param listParam(std::string name, std::string help, std::string defaultItems = {});

// A value as the code reads it: every type keeps the text; numbers, flags (0/1) and
// choices (the index) also as a number; a list its items.
struct ParamValue {
  std::string text;
  double number = 0;
  std::vector<std::string> items;
};

// What is wrong with `text` as a value of `p` ("is not a number", "is out of range
// [0, 4]", ...), or "" if nothing.
std::string valueProblem(const Param& p, const std::string& text);

// The typed value of `text`; a UserError "<where>: <name>=<text> <problem>" if wrong.
ParamValue parseValue(const Param& p, const std::string& text, const std::string& where);

// The values of one declared set (a filter step, a style, a command), checked as set.
// `where` names the set in messages ("filter blur", "style dots"); `noun` names its
// keys ("parameter", "option").
class ParamValues {
 public:
  ParamValues() = default;
  ParamValues(std::vector<Param> params, std::string where, std::string noun = "parameter");

  // The declaration of a key the user typed: UserError "<where>: unknown <noun> 'k' (known: ...)".
  const Param& find(const std::string& key) const;
  // Parses and stores a value (a later one wins; a list appends) and marks it given.
  void set(const std::string& key, const std::string& text);

  double number(std::string_view key) const;
  int integer(std::string_view key) const { return static_cast<int>(number(key)); }
  const std::string& text(std::string_view key) const;  // also a choice's name
  bool flag(std::string_view key) const { return number(key) != 0; }
  const std::vector<std::string>& list(std::string_view key) const;
  bool given(std::string_view key) const;

  // A given parameter declared onlyFor a variant other than `selector`'s value (tonemap's
  // bias, which only drago uses) would be silently ignored: UserError.
  void checkOnlyFor(std::string_view selector) const;

  const std::vector<Param>& params() const { return params_; }
  const std::string& where() const { return where_; }

 private:
  size_t index(std::string_view key) const;  // std::logic_error for an undeclared key
  std::vector<Param> params_;
  std::vector<ParamValue> values_;
  std::vector<bool> given_;
  std::string where_, noun_ = "parameter";
};

// The names of `params`, comma-separated (for messages).
std::string paramNames(const std::vector<Param>& params);

// The printer: a parameter's range and default as `stipple list` and the docs show them.
std::string describeRange(const Param& p);    // "[0, 4]", "[1, 1e+06], whole", "one of a, b", "text", ...
std::string describeDefault(const Param& p);  // the default, "required" or "not set"
// "      name: help [default X, RANGE]" (and ", VARIANT only"), one line.
std::string paramTextLine(const Param& p, const std::string& indent = "      ");
// A Markdown table: | <keyTitle> | default | range | meaning |, one row per parameter.
std::string paramMarkdownTable(const std::vector<Param>& params, const std::string& keyTitle = "parameter");
// "kernel=stucki serpentine=0": each parameter with its default, as a results file
// records what a compare method ran with (declared with those values as defaults).
std::string paramDefaults(const std::vector<Param>& params);

}  // namespace stipple
