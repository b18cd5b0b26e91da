#pragma once
// Batch runs: folders of images, shards for cluster schedulers, one output per input.
#include <string>
#include <vector>

namespace stipple {

struct BatchItem {
  std::string input;
  std::string relativeName;  // under the output folder, extension replaced
};

// Files stay as given; folders give the images in them (recursively when asked),
// sorted, so every shard of every run sees the same list. "Images" are the
// extensions the installed OpenImageIO reads.
std::vector<BatchItem> expandInputs(const std::vector<std::string>& arguments, bool recursive);

// "K/N" (1 <= K <= N): keep items K-1, K-1+N, K-1+2N, ... Throws UserError on bad text.
std::vector<BatchItem> selectShard(const std::vector<BatchItem>& items, const std::string& shard);

bool isReadableImageExtension(const std::string& extension);

}  // namespace stipple
