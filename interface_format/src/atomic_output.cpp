#include "hycoast/atomic_output.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace hycoast {

void AtomicOutput::commit() {
  if (committed_) return;
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    throw std::runtime_error(final_path_ + ": cannot rename from " + temp_path_ + ": " +
                             std::strerror(errno));
  }
  committed_ = true;
}

}  // namespace hycoast
