#include "servotree/util/atomic_write.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace servotree::util {
namespace fs = std::filesystem;

fs::path temporarySibling(const fs::path& file) {
  return file.parent_path() / ("." + file.filename().string() + ".tmp-" + std::to_string(::getpid()));
}

void writeFileAtomically(const fs::path& file, std::string_view text) {
  if (!file.parent_path().empty()) {
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    if (ec) throw std::runtime_error(file.parent_path().string() + ": cannot create the folder: " + ec.message());
  }
  const fs::path temp = temporarySibling(file);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(temp.string() + ": cannot write: " + std::strerror(errno));
  bool written = true;
  for (std::size_t done = 0; written && done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) written = false;
    else done += static_cast<std::size_t>(n);
  }
  // fsync before the rename: after a power cut the file is the old one or the new one, not empty.
  written = written && ::fsync(fd) == 0;
  const int saved_errno = errno;
  ::close(fd);
  std::error_code ec;
  if (!written) {
    fs::remove(temp, ec);
    throw std::runtime_error(temp.string() + ": cannot write: " + std::strerror(saved_errno));
  }
  fs::rename(temp, file, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw std::runtime_error(file.string() + ": cannot rename the finished file into place: " + ec.message());
  }
}

}  // namespace servotree::util
