#include "hycoast/atomic_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace hycoast {

namespace {
// fsync() of a closed file or of a directory; false with errno set on failure.
bool sync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  const int saved = errno;
  ::close(fd);
  errno = saved;
  return ok;
}

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}
}  // namespace

void AtomicOutput::commit() {
  if (committed_) return;
  // The data must reach the disk before the name does: otherwise a crash just
  // after the rename could leave FILE complete in name but empty in content.
  if (!sync_path(temp_path_)) {
    throw std::runtime_error(temp_path_ + ": cannot sync to disk: " + std::strerror(errno));
  }
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    throw std::runtime_error(final_path_ + ": cannot rename from " + temp_path_ + ": " +
                             std::strerror(errno));
  }
  committed_ = true;
  sync_path(directory_of(final_path_));  // best effort: makes the rename itself durable
}

}  // namespace hycoast
