// Atomic output files: write to a temporary name beside the target, rename on
// success. A crash or an exception never leaves a file that looks valid.
#pragma once

#include <cstdio>
#include <string>
#include <unistd.h>

namespace hycoast {

class AtomicOutput {
 public:
  explicit AtomicOutput(std::string final_path)
      : final_path_(std::move(final_path)),
        temp_path_(final_path_ + ".partial." + std::to_string(::getpid())) {}
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  ~AtomicOutput() {
    if (!committed_) std::remove(temp_path_.c_str());
  }

  // Where the writer should write.
  const std::string& temp_path() const { return temp_path_; }
  const std::string& final_path() const { return final_path_; }

  // Call once the temporary file is complete and closed; throws on failure.
  void commit();

 private:
  std::string final_path_;
  std::string temp_path_;
  bool committed_ = false;
};

}  // namespace hycoast
