#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace lab2road {

namespace {

constexpr std::string_view kTemporaryMark = ".lab2road-tmp.";

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what, int error) {
  throw std::runtime_error(path.string() + ": " + what + ": " + std::strerror(error));
}

// Writes all of `content` to `fd`; false with errno set on a short or failed write.
bool write_all(int fd, std::string_view content) {
  while (!content.empty()) {
    const ssize_t n = ::write(fd, content.data(), content.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;
      return false;
    }
    content.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// A device or fifo the user named (/dev/stdout, /dev/full, a pipe): written in place, as a shell
// redirection would; renaming a regular file over it would replace the device node.
void write_in_place(const std::filesystem::path& path, std::string_view content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) fail(path, "cannot open for writing", errno);
  if (!write_all(fd, content)) {
    const int error = errno;
    ::close(fd);
    fail(path, "write failed", error);
  }
  if (::close(fd) != 0) fail(path, "write failed (on close)", errno);
}

// Makes the rename itself durable; file systems that cannot fsync a directory say EINVAL.
void sync_directory(const std::filesystem::path& path, const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  const bool synced = ::fsync(fd) == 0 || errno == EINVAL || errno == EROFS;
  const int error = errno;
  ::close(fd);
  if (!synced) fail(path, "cannot sync its directory", error);
}

void write_through_temporary(const std::filesystem::path& path, std::string_view content, mode_t mode) {
  const std::filesystem::path temporary = atomic_temporary_path(path, static_cast<long>(::getpid()));
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, mode);
  if (fd < 0) fail(path, "cannot write (is the directory there and writable?)", errno);
  const auto give_up = [&](const char* what) {
    const int error = errno;
    ::close(fd);
    ::unlink(temporary.c_str());
    fail(path, what, error);
  };
  if (!write_all(fd, content)) give_up("write failed (disk full or file too large?)");
  if (::fsync(fd) != 0) give_up("write failed (on fsync)");
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail(path, "write failed (on close)", error);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail(path, "cannot replace the file", error);
  }
  sync_directory(path, path.parent_path());
}

}  // namespace

std::filesystem::path atomic_temporary_path(const std::filesystem::path& path, long pid) {
  std::string name(1, '.');  // appended, not "." + …: GCC 12 warns falsely on that (-Wrestrict)
  name.append(path.filename().string()).append(kTemporaryMark).append(std::to_string(pid));
  return path.parent_path() / name;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  struct stat target {};
  if (::stat(path.c_str(), &target) == 0) {
    if (S_ISDIR(target.st_mode)) fail(path, "cannot write", EISDIR);
    if (!S_ISREG(target.st_mode)) return write_in_place(path, content);
    std::error_code error;
    // A link is kept: the file it names is replaced, beside that file.
    const std::filesystem::path resolved =
        std::filesystem::is_symlink(path, error) ? std::filesystem::canonical(path, error) : path;
    return write_through_temporary(error ? path : resolved, content, target.st_mode & 07777);
  }
  write_through_temporary(path, content, 0666);  // less the umask, as any new file
}

std::size_t remove_stale_temporaries(const std::filesystem::path& dir) {
  std::size_t removed = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir.empty() ? "." : dir, error)) {
    const std::string name = entry.path().filename().string();
    const std::size_t mark = name.rfind(kTemporaryMark);
    if (name.empty() || name[0] != '.' || mark == std::string::npos) continue;
    const std::string pid_text = name.substr(mark + kTemporaryMark.size());
    if (pid_text.empty() || pid_text.size() > 9 || pid_text.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const long pid = std::stol(pid_text);
    // Alive (or not ours to signal): kept. ESRCH: no such process, so nobody will finish it.
    if (pid == static_cast<long>(::getpid()) || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code remove_error;
    if (std::filesystem::remove(entry.path(), remove_error)) ++removed;
  }
  return removed;
}

}  // namespace lab2road
