#include "util/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>
#include <utility>

#include "util/error.hpp"
#include "util/text_sink.hpp"

namespace stipple {

namespace fs = std::filesystem;

namespace {

// The temporaries being written, as a fixed table that a signal handler can walk
// (no allocation, no locks: only lock-free atomics, unlink and raise).
constexpr int kSlots = 256;
constexpr size_t kMaxPath = 4096;
struct Slot {
  std::atomic<bool> taken{false};
  std::atomic<bool> ready{false};
  char path[kMaxPath]{};
};
// constinit: zeroes in .bss, not a start-up loop writing all 1 MB (10 % of --version's time).
constinit Slot g_slots[kSlots];

int registerTemporary(const fs::path& path) {
  const std::string& text = path.native();
  if (text.size() >= kMaxPath) return -1;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (!g_slots[i].taken.compare_exchange_strong(expected, true)) continue;
    std::memcpy(g_slots[i].path, text.c_str(), text.size() + 1);
    g_slots[i].ready.store(true);
    return i;
  }
  return -1;  // more than kSlots at once: still removed by the destructor, only not on a signal
}

void unregisterTemporary(int slot) {
  if (slot < 0) return;
  g_slots[slot].ready.store(false);
  g_slots[slot].taken.store(false);
}

void removeTemporariesAndDie(int signal) {
  for (Slot& slot : g_slots)
    if (slot.ready.load()) unlink(slot.path);
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigemptyset(&fallback.sa_mask);
  sigaction(signal, &fallback, nullptr);
  raise(signal);
}

thread_local OutputGroup* t_openGroup = nullptr;

// NAME_MAX of Linux file systems: a temporary beside a legal long name must fit too.
constexpr size_t kMaxName = 255;

// ".<stem>.tmp<pid>-<n><ext>", the stem shortened (never inside a UTF-8 sequence) when
// the name would pass kMaxName. The extension stays last: libraries pick the format from it.
std::string temporaryName(const fs::path& target, unsigned counter) {
  std::string stem = target.stem().string();
  const std::string ext = target.extension().string();
  const std::string tag = ".tmp" + std::to_string(getpid()) + "-" + std::to_string(counter);
  const size_t fixed = 1 + tag.size() + ext.size();
  if (fixed + stem.size() > kMaxName) {
    size_t keep = fixed < kMaxName ? kMaxName - fixed : 0;
    while (keep > 0 && (static_cast<unsigned char>(stem[keep]) & 0xC0) == 0x80) --keep;
    stem.resize(keep);
  }
  std::string name = ".";  // built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&
  name += stem;
  name += tag;
  name += ext;
  return name.size() > kMaxName ? name.substr(0, kMaxName) : name;
}

// The permission bits of a file being replaced go to its replacement (600 stays 600).
void keepMode(const fs::path& temporary, const fs::path& target) {
  struct stat existing {};
  if (stat(target.c_str(), &existing) == 0 && S_ISREG(existing.st_mode)) chmod(temporary.c_str(), existing.st_mode & 07777);
}

void renameInto(const fs::path& temporary, const fs::path& target) {
  keepMode(temporary, target);
  if (std::rename(temporary.c_str(), target.c_str()) != 0) throw UserError(withReason("cannot write " + target.string(), errno));
}

void removeQuietly(const fs::path& path) {
  std::error_code ignored;
  fs::remove(path, ignored);
}

void writeAll(int fd, std::string_view bytes, const std::string& name) {
  for (size_t done = 0; done < bytes.size();) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw UserError(withReason("cannot write " + name, errno));
    done += static_cast<size_t>(n);
  }
}

}  // namespace

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  static std::atomic<unsigned> counter{0};
  const fs::path dir = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  if (!fs::is_directory(dir)) throw UserError("output folder does not exist: " + dir.string());
  temporary_ = dir / temporaryName(target_, counter++);
  slot_ = registerTemporary(temporary_);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  removeQuietly(temporary_);
  unregisterTemporary(slot_);
}

void AtomicFile::commit() {
  if (t_openGroup) {  // the group renames it with the run's other outputs
    t_openGroup->pending_.push_back({temporary_, target_, slot_});
  } else {
    renameInto(temporary_, target_);
    unregisterTemporary(slot_);
  }
  committed_ = true;
}

std::string AtomicFile::userMessage(const std::string& message) const {
  std::string out = message;
  const std::string tmp = temporary_.string(), user = target_.string();
  for (size_t at = 0; (at = out.find(tmp, at)) != std::string::npos; at += user.size()) out.replace(at, tmp.size(), user);
  return out;
}

OutputGroup::OutputGroup() : enclosing_(t_openGroup) { t_openGroup = this; }

OutputGroup::~OutputGroup() {
  t_openGroup = enclosing_;
  for (const Pending& p : pending_) {
    removeQuietly(p.temporary);
    unregisterTemporary(p.slot);
  }
  for (auto it = createdFolders_.rbegin(); it != createdFolders_.rend(); ++it) removeQuietly(*it);  // if still empty
}

void OutputGroup::commitAll() {
  t_openGroup = enclosing_;
  for (; !pending_.empty(); pending_.erase(pending_.begin())) {
    renameInto(pending_.front().temporary, pending_.front().target);
    unregisterTemporary(pending_.front().slot);
  }
  createdFolders_.clear();
}

void createOutputFolder(const fs::path& folder) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = folder; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    missing.insert(missing.begin(), p);
    if (p == p.parent_path()) break;
  }
  for (const fs::path& p : missing) {
    if (mkdir(p.c_str(), 0777) != 0 && errno != EEXIST)
      throw UserError(withReason("cannot create output folder " + folder.string(), errno));
    if (t_openGroup) t_openGroup->createdFolders_.push_back(p);
  }
  if (!fs::is_directory(folder, ec)) throw UserError("cannot create output folder " + folder.string() + ": not a folder");
}

void writeTextAtomically(const std::string& target, const std::function<void(TextSink&)>& produce) {
  if (target == "-") {
    std::fflush(stdout);
    TextSink sink([](std::string_view piece) { writeAll(STDOUT_FILENO, piece, "standard output"); });
    produce(sink);
    sink.finish();
    return;
  }
  AtomicFile file(target);
  const int fd = open(file.temporaryPath().c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw UserError(withReason("cannot write " + target, errno));
  try {
    TextSink sink([&](std::string_view piece) { writeAll(fd, piece, target); });
    produce(sink);
    sink.finish();
  } catch (...) {
    close(fd);
    throw;
  }
  if (close(fd) != 0) throw UserError(withReason("cannot write " + target, errno));
  file.commit();
}

void writeFileAtomically(const std::string& target, std::string_view bytes) {
  writeTextAtomically(target, [&](TextSink& out) { out << bytes; });  // larger than the buffer: written directly
}

void installTemporaryCleanup() {
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction current {};
    if (sigaction(signal, nullptr, &current) != 0 || current.sa_handler == SIG_IGN) continue;
    struct sigaction cleanup {};
    cleanup.sa_handler = removeTemporariesAndDie;
    sigemptyset(&cleanup.sa_mask);
    sigaction(signal, &cleanup, nullptr);
  }
}

void refuseOverwritingInputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs) {
  std::set<std::pair<dev_t, ino_t>> inputFiles;
  for (const std::string& in : inputs) {
    struct stat s {};
    if (!in.empty() && in != "-" && stat(in.c_str(), &s) == 0) inputFiles.insert({s.st_dev, s.st_ino});
  }
  std::set<std::pair<dev_t, ino_t>> existing;
  std::set<fs::path> planned;
  for (const std::string& out : outputs) {
    if (out.empty() || out == "-") continue;
    struct stat s {};
    if (stat(out.c_str(), &s) == 0) {
      if (inputFiles.count({s.st_dev, s.st_ino})) throw UserError(out + ": output would overwrite its input");
      if (!existing.insert({s.st_dev, s.st_ino}).second) throw UserError(out + ": two outputs would be the same file");
    }
    std::error_code ec;
    const fs::path resolved = fs::weakly_canonical(out, ec);
    if (!planned.insert(ec ? fs::path(out).lexically_normal() : resolved).second)
      throw UserError(out + ": two outputs would be the same file");
  }
}

}  // namespace stipple
