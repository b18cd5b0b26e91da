// Small files and named pipes read whole, with caps on the size and on the wait.
#include "util/read_file.hpp"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <thread>

#include "test_support.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {

using testing::TempDir;

// Restores the default wait at the end of a test.
// Writes `bytes` into the pipe in `pieces`, pausing after each but the last (a slow writer).
std::thread writer(const std::string& path, std::string bytes, int pieces, std::chrono::milliseconds pause) {
  return std::thread([=] {
    const int fd = open(path.c_str(), O_WRONLY);  // waits for the reader
    if (fd < 0) return;
    const size_t step = bytes.size() / pieces + 1;
    for (size_t at = 0; at < bytes.size(); at += step) {
      if (write(fd, bytes.data() + at, std::min(step, bytes.size() - at)) < 0) break;
      if (at + step < bytes.size()) std::this_thread::sleep_for(pause);
    }
    close(fd);
  });
}

TEST(ReadFile, NamedPipeIsReadWholeFromASlowWriter) {
  TempDir dir;
  const std::string pipe = dir / "p";
  ASSERT_EQ(mkfifo(pipe.c_str(), 0600), 0);
  std::string bytes(300000, '\0');
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 7919 % 251);
  const testing::PipeWait wait(2);
  std::thread w = writer(pipe, bytes, 5, std::chrono::milliseconds(100));
  EXPECT_EQ(readSmallFile(pipe, "table"), bytes);
  w.join();
}

TEST(ReadFile, NamedPipeWithoutAWriterGivesUp) {
  TempDir dir;
  const std::string pipe = dir / "p";
  ASSERT_EQ(mkfifo(pipe.c_str(), 0600), 0);
  const testing::PipeWait wait(0.3);
  const auto start = std::chrono::steady_clock::now();
  try {
    readSmallFile(pipe, "table");
    ADD_FAILURE() << "read a pipe nobody wrote";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), pipe + ": named pipe gave no data for 0.3 s (no writer?)");
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(3));
}

TEST(ReadFile, NamedPipeThatStallsOrOverflowsIsRefused) {
  TempDir dir;
  const std::string pipe = dir / "p";
  ASSERT_EQ(mkfifo(pipe.c_str(), 0600), 0);
  const testing::PipeWait wait(0.3);
  std::signal(SIGPIPE, SIG_IGN);  // the writers find the pipe closed
  // A writer that stops half way for longer than the wait, without closing.
  std::thread stall = writer(pipe, std::string(2000, 'x'), 2, std::chrono::milliseconds(1000));
  EXPECT_THROW(readSmallFile(pipe, "table"), UserError);
  stall.join();
  std::thread flood = writer(pipe, std::string(5000, 'x'), 1, std::chrono::milliseconds(0));
  try {
    readNamedPipe(pipe, "table", 1000, "too large", [](const char*, size_t) {});
    ADD_FAILURE() << "read past the cap";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "too large");
  }
  flood.join();
  std::signal(SIGPIPE, SIG_DFL);
}

TEST(ReadFile, RegularFilesAreCappedAndDevicesRefused) {
  TempDir dir;
  std::ofstream(dir / "t.txt") << std::string(2000, 'x');
  EXPECT_EQ(readSmallFile(dir / "t.txt", "table").size(), 2000u);
  EXPECT_THROW(readSmallFile(dir / "t.txt", "table", 1999), UserError);
  EXPECT_THROW(readSmallFile("/dev/zero", "table"), UserError);
  EXPECT_THROW(readSmallFile(dir.path().string(), "table"), UserError);
}

}  // namespace
}  // namespace stipple
