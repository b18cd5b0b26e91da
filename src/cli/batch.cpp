#include "cli/batch.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "util/error.hpp"

namespace stipple {

namespace fs = std::filesystem;

namespace {

std::string lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// OpenImageIO's "extension_list": "tiff:tif,tiff;openexr:exr;...".
const std::set<std::string>& readableExtensions() {
  static const std::set<std::string> extensions = [] {
    std::set<std::string> out;
    const std::string list = OIIO::get_string_attribute("extension_list");
    for (size_t pos = 0; pos < list.size();) {
      const size_t end = std::min(list.find(';', pos), list.size());
      const std::string entry = list.substr(pos, end - pos);
      const size_t colon = entry.find(':');
      std::string exts = colon == std::string::npos ? entry : entry.substr(colon + 1);
      for (size_t p = 0; p <= exts.size();) {
        const size_t comma = std::min(exts.find(',', p), exts.size());
        if (comma > p) out.insert(lowercase(exts.substr(p, comma - p)).insert(0, 1, '.'));
        p = comma + 1;
      }
      pos = end + 1;
    }
    return out;
  }();
  return extensions;
}

void addFolder(const fs::path& folder, bool recursive, std::vector<BatchItem>& items) {
  std::vector<fs::path> found;
  auto consider = [&](const fs::directory_entry& e) {
    if (e.is_regular_file() && isReadableImageExtension(e.path().extension().string())) found.push_back(e.path());
  };
  if (recursive) {
    for (const auto& e : fs::recursive_directory_iterator(folder)) consider(e);
  } else {
    for (const auto& e : fs::directory_iterator(folder)) consider(e);
  }
  std::sort(found.begin(), found.end());
  for (const fs::path& p : found) items.push_back({p.string(), fs::relative(p, folder).string()});
}

}  // namespace

bool isReadableImageExtension(const std::string& extension) {
  return readableExtensions().count(lowercase(extension)) > 0;
}

std::vector<BatchItem> expandInputs(const std::vector<std::string>& arguments, bool recursive) {
  std::vector<BatchItem> items;
  for (const std::string& a : arguments) {
    std::error_code ec;
    if (fs::is_directory(a, ec)) {
      const size_t before = items.size();
      addFolder(a, recursive, items);
      if (items.size() == before) throw UserError(a + ": no images in this folder");
    } else {
      items.push_back({a, fs::path(a).filename().string()});
    }
  }
  return items;
}

std::vector<BatchItem> selectShard(const std::vector<BatchItem>& items, const std::string& shard) {
  const size_t slash = shard.find('/');
  size_t k = 0, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument(shard);
    k = std::stoul(shard.substr(0, slash));
    n = std::stoul(shard.substr(slash + 1));
  } catch (const std::exception&) {
    throw UserError("bad --shard '" + shard + "': want K/N, e.g. 3/8");
  }
  if (n == 0 || k == 0 || k > n) throw UserError("bad --shard '" + shard + "': want 1 <= K <= N");
  std::vector<BatchItem> kept;
  for (size_t i = k - 1; i < items.size(); i += n) kept.push_back(items[i]);
  return kept;
}

}  // namespace stipple
