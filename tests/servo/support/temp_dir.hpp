// A fresh folder under the system temp folder for one test, removed when it goes out of scope.
#pragma once

#include <filesystem>
#include <string>

namespace servotree::servo::testing {

class TempDir {
 public:
  explicit TempDir(const std::string& tag);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace servotree::servo::testing
