// Atomic file output: temporary file in the target's directory, write, fsync,
// rename over the target. A failure removes the temporary and leaves the target
// as it was.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

#include "hatch/core/error.h"
#include "hatch/output/write.h"

namespace hatch {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& cause) {
  throw Error(Error::Kind::Output, path, cause);
}

std::string errnoText(int err) { return std::strerror(err); }

// The open temporary; removed on destruction unless committed.
struct TempFile {
  std::string path;
  int fd = -1;
  bool committed = false;
  ~TempFile() {
    if (fd >= 0) ::close(fd);
    if (!committed && !path.empty()) ::unlink(path.c_str());
  }
};

// Checks that `dir` exists and is a directory, with a message a user can act on.
void checkDirectory(const std::string& path, const std::string& dir) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ENOENT) fail(path, "directory '" + dir + "' does not exist");
    if (err == ENOTDIR) fail(path, "'" + dir + "' is not a directory (a parent is a file)");
    fail(path, "cannot access directory '" + dir + "': " + errnoText(err));
  }
  if (!S_ISDIR(st.st_mode)) fail(path, "'" + dir + "' is not a directory");
}

// Creates ".<name>.tmp-<pid>-<random>" next to the target (O_EXCL: never reuses a file).
void createTemp(const std::string& path, const std::filesystem::path& dir, const std::string& name, TempFile& temp) {
  std::random_device seed;
  for (int attempt = 0; attempt < 32; ++attempt) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, "%ld-%08x", static_cast<long>(::getpid()), static_cast<unsigned>(seed()));
    const std::string candidate = (dir / ("." + name + ".tmp-" + suffix)).string();
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      temp.path = candidate;
      temp.fd = fd;
      return;
    }
    const int err = errno;
    if (err == EEXIST || err == EINTR) continue;
    if (err == EACCES || err == EPERM || err == EROFS)
      fail(path, "cannot create a file in '" + dir.string() + "': " + errnoText(err));
    fail(path, "cannot create a temporary file in '" + dir.string() + "': " + errnoText(err));
  }
  fail(path, "cannot find a free temporary file name in '" + dir.string() + "'");
}

void writeAll(const std::string& path, int fd, const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path, "write failed: " + errnoText(errno));
    }
    done += static_cast<size_t>(n);
  }
}

// A symbolic link to an existing file is written through (the link stays a link);
// anything else is replaced in place.
std::filesystem::path resolveTarget(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_symlink(path, ec)) return path;
  const std::filesystem::path real = std::filesystem::canonical(path, ec);
  return ec ? std::filesystem::path(path) : real;
}

// Best effort: makes the rename itself durable.
void syncDirectory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void writeFileAtomic(const std::string& path, const std::string& text) {
  if (path.empty()) throw Error(Error::Kind::Usage, "", "the output path is empty");
  const std::filesystem::path target = resolveTarget(path);
  const std::string name = target.filename().string();
  if (name.empty() || name == "." || name == "..") fail(path, "the output path names a directory, not a file");
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  checkDirectory(path, dir.string());

  // An existing target must be a regular file (or a link to one); its mode is kept
  struct stat old {};
  const bool exists = ::stat(target.c_str(), &old) == 0;
  if (exists && S_ISDIR(old.st_mode)) fail(path, "is a directory");
  // (renaming over a device or fifo, e.g. /dev/null as root, would replace it)
  if (exists && !S_ISREG(old.st_mode)) fail(path, "is not a regular file");

  TempFile temp;
  createTemp(path, dir, name, temp);
  writeAll(path, temp.fd, text);
  if (exists) ::fchmod(temp.fd, old.st_mode & 07777);  // best effort
  if (::fsync(temp.fd) != 0) fail(path, "cannot flush to disk: " + errnoText(errno));
  const int fd = temp.fd;
  temp.fd = -1;
  if (::close(fd) != 0) fail(path, "cannot close the file: " + errnoText(errno));
  if (::rename(temp.path.c_str(), target.c_str()) != 0) fail(path, "cannot replace the file: " + errnoText(errno));
  temp.committed = true;
  syncDirectory(dir);
}

}  // namespace hatch
