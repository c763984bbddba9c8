#include "support/temp_dir.hpp"

#include <chrono>
#include <unistd.h>

namespace servotree::servo::testing {

TempDir::TempDir(const std::string& tag) {
  const auto ticks = std::chrono::steady_clock::now().time_since_epoch().count();
  path_ = std::filesystem::temp_directory_path() /
          ("servotree-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(ticks));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace servotree::servo::testing
