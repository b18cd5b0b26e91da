#pragma once
// Output that appears whole or not at all: written to a temporary file beside
// the target and renamed over it on commit(); removed if never committed.
#include <filesystem>
#include <string>

namespace stipple {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Where to write; the file does not exist yet.
  const std::filesystem::path& temporaryPath() const { return temporary_; }
  const std::filesystem::path& target() const { return target_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

// Writes `bytes` to `target` atomically; "-" writes to standard output.
void writeFileAtomically(const std::string& target, const std::string& bytes);

}  // namespace stipple
