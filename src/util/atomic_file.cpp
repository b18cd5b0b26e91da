#include "util/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "util/error.hpp"

namespace stipple {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  static std::atomic<unsigned> counter{0};
  const fs::path dir = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  if (!fs::is_directory(dir)) throw UserError("output folder does not exist: " + dir.string());
  // Keep the extension last: libraries pick the format from it.
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
  std::string name = ".";
  name += target_.stem().string();
  name += ".tmp" + std::to_string(getpid()) + "-" + std::to_string(counter++);
  name += target_.extension().string();
  temporary_ = dir / name;
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove(temporary_, ignored);
  }
}

void AtomicFile::commit() {
  std::error_code ec;
  fs::rename(temporary_, target_, ec);
  if (ec) throw UserError("cannot write " + target_.string() + ": " + ec.message());
  committed_ = true;
}

void writeFileAtomically(const std::string& target, const std::string& bytes) {
  if (target == "-") {
    std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::cout.flush();
    return;
  }
  AtomicFile file(target);
  {
    std::ofstream out(file.temporaryPath(), std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) throw UserError("cannot write " + target);
  }
  file.commit();
}

}  // namespace stipple
