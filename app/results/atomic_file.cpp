#include "atomic_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "ntrailer/error.hpp"

namespace ntrailer {

namespace {
/// Writes all of `pieces` to `fd` (writev, up to kBatch pieces a call); returns 0 or the errno of
/// the failure.
int write_all(int fd, const std::vector<std::string_view>& pieces) {
  constexpr int kBatch = 256;
  std::size_t i = 0, at = 0;  // the next byte: pieces[i][at]
  for (;;) {
    iovec v[kBatch];
    int n = 0;
    for (std::size_t j = i; j < pieces.size() && n < kBatch; ++j) {
      const std::string_view p = pieces[j].substr(j == i ? at : 0);
      if (!p.empty()) v[n++] = {const_cast<char*>(p.data()), p.size()};
    }
    if (n == 0) return 0;
    const ssize_t w = ::writev(fd, v, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return w < 0 ? errno : EIO;
    for (auto left = static_cast<std::size_t>(w); left > 0;) {  // past what was written
      const std::size_t rest = pieces[i].size() - at;
      if (left < rest) {
        at += left;
        break;
      }
      left -= rest;
      ++i;
      at = 0;
    }
  }
}
}  // namespace

void write_atomically(const std::filesystem::path& file, const std::string& text) {
  write_atomically(file, std::vector<std::string_view>{text});
}

void write_atomically(const std::filesystem::path& file, const std::vector<std::string_view>& pieces) {
  const std::filesystem::path tmp = file.string() + ".partial-" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(errno));
  int error = write_all(fd, pieces);
  if (::close(fd) != 0 && !error) error = errno;
  if (error) {
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(error));
  }
  std::filesystem::rename(tmp, file);
}

FolderLock::FolderLock(const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  const std::filesystem::path file = folder / ".lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    throw InputError(folder.string() + ": the folder is in use by another ntrailer process" +
                     (n > 0 ? " (pid " + std::string(pid, static_cast<std::size_t>(n)) + ")" : std::string()) +
                     "; wait for it or choose another --out");
  }
  const std::string me = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) == 0) write_all(fd_, {me});  // only for the message above
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace ntrailer
