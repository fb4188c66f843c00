// Atomic output: failures leave nothing behind and never truncate an existing file.
// The failures are chosen to work as root too (permission bits do not stop root).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "hatch/core/error.h"
#include "hatch/output/write.h"
#include "support/mesh_suite.h"
#include "sample_drawing.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;
using test::readFile;

std::vector<std::string> listDir(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Runs `f`, expects Error(Output) naming `path`; returns the message.
template <class F>
std::string expectOutputError(F f, const std::string& path) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Output) << e.what();
    EXPECT_EQ(e.file(), path);
    return e.what();
  }
  ADD_FAILURE() << "no error for " << path;
  return "";
}

TEST(Atomic, WritesAndReplacesLeavingNoTemporaries) {
  const std::string dir = test::tempDir("atomic-ok");
  const std::string file = dir + "/camera.json";
  writeFileAtomic(file, "first version, longer than the second");
  EXPECT_EQ(readFile(file), "first version, longer than the second");
  ::chmod(file.c_str(), 0640);
  writeFileAtomic(file, "second");
  EXPECT_EQ(readFile(file), "second");
  struct stat st {};
  ASSERT_EQ(::stat(file.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u) << "the replaced file keeps its mode";
  writeFileAtomic(file, "");
  EXPECT_EQ(readFile(file), "");
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"camera.json"});
  // A bare file name goes to the current directory
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  writeFileAtomic("bare.txt", "x");
  fs::current_path(cwd);
  EXPECT_EQ(readFile(dir + "/bare.txt"), "x");
}

TEST(Atomic, SymbolicLinkIsWrittenThrough) {
  const std::string dir = test::tempDir("atomic-symlink");
  fs::create_directory(dir + "/real");
  writeFileAtomic(dir + "/real/drawing.svg", "old");
  fs::create_symlink("real/drawing.svg", dir + "/link.svg");
  writeFileAtomic(dir + "/link.svg", "new");
  EXPECT_TRUE(fs::is_symlink(dir + "/link.svg"));
  EXPECT_EQ(readFile(dir + "/real/drawing.svg"), "new");
  EXPECT_EQ(listDir(dir + "/real"), std::vector<std::string>{"drawing.svg"});
  EXPECT_EQ(listDir(dir), (std::vector<std::string>{"link.svg", "real"}));
}

TEST(Atomic, MissingDirectoryThrowsAndCreatesNothing) {
  const std::string dir = test::tempDir("atomic-missing");
  for (const char* name : {"/no/such/dir/out.svg", "/no/out.pdf", "/no/out.png"}) {
    const std::string path = dir + name;
    const std::string msg =
        expectOutputError([&] { writeDrawing(test::sampleDrawing(), path, OutputParams{}); }, path);
    EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
  }
  EXPECT_TRUE(listDir(dir).empty());
}

TEST(Atomic, ParentIsAFile) {
  const std::string dir = test::tempDir("atomic-parent-file");
  writeFileAtomic(dir + "/plain", "I am a file");
  const std::string path = dir + "/plain/out.svg";
  const std::string msg = expectOutputError([&] { writeFileAtomic(path, "data"); }, path);
  EXPECT_NE(msg.find("not a directory"), std::string::npos) << msg;
  EXPECT_EQ(readFile(dir + "/plain"), "I am a file");
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"plain"});
}

TEST(Atomic, TargetIsADirectory) {
  const std::string dir = test::tempDir("atomic-target-dir");
  fs::create_directory(dir + "/out.svg");
  writeFileAtomic(dir + "/out.svg/inside", "keep");
  const std::string path = dir + "/out.svg";
  const std::string msg = expectOutputError([&] { writeDrawing(test::sampleDrawing(), path, OutputParams{}); }, path);
  EXPECT_NE(msg.find("directory"), std::string::npos) << msg;
  EXPECT_TRUE(fs::is_directory(path));
  EXPECT_EQ(readFile(dir + "/out.svg/inside"), "keep");
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"out.svg"});
}

TEST(Atomic, FifosAndDevicesAreNeverReplaced) {
  // (checked on a fifo in a temporary directory: a regression must not be able to
  // replace the machine's /dev/null)
  const std::string dir = test::tempDir("atomic-fifo");
  ASSERT_EQ(::mkfifo((dir + "/pipe.svg").c_str(), 0644), 0);
  const std::string msg = expectOutputError([&] { writeFileAtomic(dir + "/pipe.svg", "x"); }, dir + "/pipe.svg");
  EXPECT_NE(msg.find("not a regular file"), std::string::npos) << msg;
  struct stat st {};
  ASSERT_EQ(::stat((dir + "/pipe.svg").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"pipe.svg"});
}

TEST(Atomic, FailedWriteNeverTruncatesTheExistingFile) {
  // A file-size limit makes write() fail with EFBIG part-way, even for root
  const std::string dir = test::tempDir("atomic-efbig");
  const std::string path = dir + "/drawing.svg";
  const std::string old = "<svg>the previous drawing</svg>";
  writeFileAtomic(path, old);
  struct rlimit saved {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  struct rlimit small = saved;
  small.rlim_cur = 1024;  // the sample SVG is ~3.4 kB
  auto previous = ::signal(SIGXFSZ, SIG_IGN);  // else the kernel kills the process
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string msg =
      expectOutputError([&] { writeDrawing(test::sampleDrawing(), path, OutputParams{}); }, path);
  ::setrlimit(RLIMIT_FSIZE, &saved);
  ::signal(SIGXFSZ, previous);
  EXPECT_NE(msg.find("write failed"), std::string::npos) << msg;
  EXPECT_EQ(readFile(path), old);
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"drawing.svg"}) << "temporary left behind";
  // And the same write succeeds once the limit is gone
  writeDrawing(test::sampleDrawing(), path, OutputParams{});
  EXPECT_GT(readFile(path).size(), 1024u);
}

// Child-process exit codes of the read-only check
enum : int { kThrewPermission = 0, kNoError = 10, kWrongError = 11, kSetuidFailed = 12 };

int tryWriteReadOnly(const std::string& path) {
  try {
    writeFileAtomic(path, "new");
  } catch (const Error& e) {
    const bool ok = e.kind() == Error::Kind::Output && std::string(e.what()).find("ermission") != std::string::npos;
    return ok ? kThrewPermission : kWrongError;
  }
  return kNoError;
}

TEST(Atomic, ReadOnlyDirectoryGivesAClearMessage) {
  const std::string dir = test::tempDir("atomic-readonly");
  const std::string path = dir + "/existing.svg";
  writeFileAtomic(path, "old");
  ::chmod(dir.c_str(), 0555);
  int code = -1;
  if (::geteuid() != 0) {
    code = tryWriteReadOnly(path);
  } else {
    // Root ignores permission bits: check as user "nobody" in a child process
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(kSetuidFailed);
      ::_exit(tryWriteReadOnly(path));
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    code = WEXITSTATUS(status);
  }
  ::chmod(dir.c_str(), 0755);
  if (code == kSetuidFailed) GTEST_SKIP() << "cannot drop root privileges here";
  EXPECT_EQ(code, kThrewPermission) << "10: no error, 11: not Error(Output) mentioning the permission";
  EXPECT_EQ(readFile(path), "old");
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"existing.svg"});
}

}  // namespace
}  // namespace hatch
