#pragma once
// Output that appears whole or not at all: written to a temporary file beside
// the target and renamed over it on commit(); removed if never committed, and
// on SIGINT, SIGTERM and SIGHUP (installTemporaryCleanup). A replaced file keeps
// its permission bits.
//
// The outputs of one run are grouped by an OutputGroup: while one is open on the
// thread, commit() hands the temporary to the group, and the files appear together
// when the group commits, so that a run that fails part way leaves nothing it made.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace stipple {

class TextSink;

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
  // A library's message about the temporary, told about the user's file instead.
  std::string userMessage(const std::string& message) const;

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  int slot_ = -1;  // in the table the signal handler cleans
  bool committed_ = false;
};

class OutputGroup {
 public:
  OutputGroup();
  ~OutputGroup();  // without commitAll(): the temporaries and the folders it created are removed
  OutputGroup(const OutputGroup&) = delete;
  OutputGroup& operator=(const OutputGroup&) = delete;
  void commitAll();

 private:
  friend class AtomicFile;
  friend void createOutputFolder(const std::filesystem::path& folder);
  struct Pending {
    std::filesystem::path temporary, target;
    int slot;
  };
  std::vector<Pending> pending_;
  std::vector<std::filesystem::path> createdFolders_;  // outermost first
  OutputGroup* enclosing_;
};

// Creates `folder` and its missing parents (UserError with the reason when it cannot);
// an open OutputGroup removes the ones it made if the run fails.
void createOutputFolder(const std::filesystem::path& folder);

// Writes `bytes` to `target` atomically; "-" writes to standard output. Every write,
// the flush and the close are checked (a full disk, a closed stdout are errors).
void writeFileAtomically(const std::string& target, std::string_view bytes);
// The same for text made by `produce` through a buffer (TextSink), never held whole.
void writeTextAtomically(const std::string& target, const std::function<void(TextSink&)>& produce);

// Removes the registered temporaries when the process gets SIGINT, SIGTERM or SIGHUP,
// then dies of the signal. Signals the process ignores (nohup) stay ignored.
void installTemporaryCleanup();

// Throws UserError before any work when an output is one of the inputs (the same
// file, through symbolic or hard links) or two outputs are the same file.
void refuseOverwritingInputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs);

}  // namespace stipple
