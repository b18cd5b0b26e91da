#include "cli/batch.hpp"

#include <algorithm>
#include <charconv>
#include <string_view>
#include <filesystem>
#include <set>

#include "io/image_input.hpp"
#include "util/error.hpp"
#include "util/text.hpp"

namespace stipple {

namespace fs = std::filesystem;

namespace {

constexpr size_t kMaxShards = 1'000'000;

void addFolder(const fs::path& folder, bool recursive, std::vector<BatchItem>& items) {
  std::vector<fs::path> found;
  // An entry that cannot be looked at (a symbolic link loop) is listed anyway: its job
  // fails with the reason and the batch goes on.
  auto consider = [&](const fs::directory_entry& e) {
    std::error_code ec;
    if (e.is_directory(ec) || !isReadableImageExtension(e.path().extension().string())) return;
    if (e.is_regular_file(ec) || ec) found.push_back(e.path());
  };
  std::error_code ec;
  if (recursive) {
    auto it = fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, ec);
    for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) consider(*it);
  } else {
    auto it = fs::directory_iterator(folder, ec);
    for (; !ec && it != fs::directory_iterator(); it.increment(ec)) consider(*it);
  }
  if (ec) throw UserError(withReason(folder.string() + ": cannot list the folder", ec.value()));
  std::sort(found.begin(), found.end());
  for (const fs::path& p : found) items.push_back({p.string(), p.lexically_relative(folder).string()});  // fs::relative follows links: a loop threw
}

}  // namespace

bool isReadableImageExtension(const std::string& extension) {
  const std::string lower = lowercase(extension);
  // The binary reads these itself: a folder of them is listed without the image module.
  if (lower == ".png" || lower == ".jpg" || lower == ".jpeg") return true;
  return readableImageExtensions().count(lower) > 0;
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
  // Digits only, whole: std::stoul took "-1" as 2^64 - 1 and "2x" as 2.
  const auto whole = [&](std::string_view text, size_t& value) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return !text.empty() && error == std::errc() && end == text.data() + text.size();
  };
  const size_t slash = shard.find('/');
  size_t k = 0, n = 0;
  if (slash == std::string::npos || !whole(std::string_view(shard).substr(0, slash), k) ||
      !whole(std::string_view(shard).substr(slash + 1), n))
    throw UserError("bad --shard '" + shard + "': want K/N, e.g. 3/8");
  if (n == 0 || k == 0 || k > n || n > kMaxShards)
    throw UserError("bad --shard '" + shard + "': want 1 <= K <= N <= " + std::to_string(kMaxShards));
  std::vector<BatchItem> kept;
  for (size_t i = k - 1; i < items.size(); i += n) kept.push_back(items[i]);
  return kept;
}

}  // namespace stipple
