#include "feedsim/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace feedsim {
namespace {

std::string folderOf(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? "." : dir.string();
}

}  // namespace

Status writeFileAtomically(const std::string& path, const std::string& text, const std::string& what) {
  // A new file (O_EXCL: never an existing file or link), named after the target, the process
  // and a counter; the mode is 0666 less the umask, as for an ordinary file.
  static unsigned counter = 0;
  std::string tmp;
  int fd = -1;
  for (int attempt = 0; fd < 0 && attempt < 100; ++attempt) {
    tmp = (fs::path(folderOf(path)) / ("." + fs::path(path).filename().string() + "." + std::to_string(::getpid()) +
                                        "." + std::to_string(counter++) + ".tmp")).string();
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) return fail(path, "cannot write " + what + " (" + std::strerror(errno) + ")");
  const char* p = text.data();
  std::size_t left = text.size();
  int error = 0;
  while (left > 0 && !error) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) error = n < 0 ? errno : EIO;
    else p += n, left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && !error) error = errno;
  if (!error && std::rename(tmp.c_str(), path.c_str()) != 0) error = errno;
  if (error) {
    std::remove(tmp.c_str());
    return fail(path, "cannot write " + what + " (" + std::strerror(error) + ")");
  }
  return {};
}

Status checkWritable(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (path.empty()) return Error{"cannot write " + what + ": empty path"};
  if (fs::is_directory(path, ec)) return fail(path, "cannot write " + what + ": is a folder");
  const std::string dir = folderOf(path);
  if (!fs::is_directory(dir, ec)) return fail(path, "cannot write " + what + ": the folder '" + dir + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0) return fail(path, "cannot write " + what + ": the folder '" + dir + "' is not writable");
  if (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0 && fs::is_regular_file(path, ec))
    return fail(path, "cannot write " + what + ": the file is not writable");
  return {};
}

}  // namespace feedsim
