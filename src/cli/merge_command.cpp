#include "cli/merge_command.hpp"

#include <charconv>
#include <filesystem>
#include <map>
#include <memory>

#include "params/param_cli.hpp"
#include "render/streamed_drawing.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/read_file.hpp"

namespace stipple {

namespace {

// A tile's own line after the SVG header: "<!-- stipple tile K/N -->\n", removed from
// `body`. K and N, or {0, 0} when the file has none (a run without --tile).
std::pair<int, int> takeTileLine(std::string& body, const std::string& path) {
  const std::string prefix = "<!-- stipple tile ";
  if (body.rfind(prefix, 0) != 0) return {0, 0};
  const size_t end = body.find(" -->\n");
  const size_t slash = body.find('/', prefix.size());
  int k = 0, n = 0;
  const char* text = body.data();
  if (end == std::string::npos || slash == std::string::npos || slash > end ||
      std::from_chars(text + prefix.size(), text + slash, k).ptr != text + slash ||
      std::from_chars(text + slash + 1, text + end, n).ptr != text + end || k < 1 || k > n)
    throw UserError(path + ": bad tile line");
  body.erase(0, end + 5);
  return {k, n};
}

}  // namespace

std::string mergedTiles(const std::vector<std::string>& tiles, bool svg) {
  if (tiles.empty()) throw UserError("merge: no tiles given");
  std::map<int, DrawingParts> byIndex;  // SVG: by K
  std::vector<DrawingParts> inOrder;
  int count = 0;
  for (const std::string& path : tiles) {
    // A tile is one band's worth of marks at most a few hundred MB: read whole.
    DrawingParts parts = splitDrawing(readSmallFile(path, "tile", size_t{1} << 34), svg, path);
    if (!svg) {
      inOrder.push_back(std::move(parts));
      continue;
    }
    const auto [k, n] = takeTileLine(parts.body, path);
    if (n == 0) throw UserError(path + ": no tile line: not written by stipple --tile K/N");
    if (count != 0 && n != count)
      throw UserError(path + ": tile " + std::to_string(k) + "/" + std::to_string(n) + " of another split (" +
                      std::to_string(count) + " tiles)");
    count = n;
    if (!byIndex.emplace(k, std::move(parts)).second) throw UserError(path + ": tile " + std::to_string(k) + " given twice");
  }
  if (svg) {
    if (static_cast<int>(byIndex.size()) != count) {
      for (int k = 1; k <= count; ++k)
        if (!byIndex.count(k))
          throw UserError("merge: tile " + std::to_string(k) + "/" + std::to_string(count) + " is missing");
    }
    for (auto& [k, parts] : byIndex) inOrder.push_back(std::move(parts));
  }
  std::string out = inOrder.front().header;
  for (size_t i = 0; i < inOrder.size(); ++i) {
    if (inOrder[i].header != inOrder.front().header || inOrder[i].footer != inOrder.front().footer)
      throw UserError((svg ? std::string("merge: tile ") + std::to_string(i + 1) : tiles[i]) +
                      ": drawn for another image or other options than the first tile");
    out += inOrder[i].body;
  }
  return out + inOrder.front().footer;
}

std::vector<Param> mergeParams() {
  return {
      listParam("tiles", "The tiles' files: all N; CSV tiles in the order of K").byPosition().mandatory(),
      textParam("output", "The merged drawing (.svg or .csv, as the tiles)").spelled({"-o", "--output"}).mandatory(),
  };
}

void registerMergeCommand(CLI::App& app) {
  auto values = std::make_shared<ParamValues>(mergeParams(), "merge", "option");
  CLI::App* sub = app.add_subcommand("merge", kMergeSummary);
  addParamOptions(*sub, *values);
  sub->callback([values] {
    const std::string& output = values->text("output");
    const std::vector<std::string>& tiles = values->list("tiles");
    const std::string ext = std::filesystem::path(output).extension().string();
    if (ext != ".svg" && ext != ".csv") throw UserError(output + ": merge writes .svg or .csv");
    for (const std::string& tile : tiles)
      if (std::filesystem::path(tile).extension().string() != ext)
        throw UserError(tile + ": not a " + ext + " file, as the output is");
    refuseOverwritingInputs({output}, tiles);
    writeFileAtomically(output, mergedTiles(tiles, ext == ".svg"));
  });
}

}  // namespace stipple
