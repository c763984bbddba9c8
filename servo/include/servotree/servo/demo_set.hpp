// A set of demonstrations: a folder whose sub-folders are demo folders (demo.json + images).
// Loads every manifest and only the first frame of each demo (what selection compares against),
// with the first frame's flow-ready grey image cached; full demos are read on demand.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "servotree/servo/demo.hpp"

namespace servotree::servo {

struct DemoSetEntry {
  std::filesystem::path dir;  // the demo folder
  // All frames' metadata; only frames[0] has its images loaded.
  Demonstration demo;
  cv::Mat first_gray;         // flowInputGray(demo.frames[0].rgb), cached for selection
  const DemoFrame& first() const { return demo.frames.front(); }
};

class DemoSet {
 public:
  // Reads every sub-folder of `root` as a demo, in name order. Hidden sub-folders (name starting
  // with '.', e.g. a save in progress) and plain files are skipped. Throws DemoFormatError if
  // `root` is not a folder, holds no demo, or a sub-folder is not a valid demo.
  static DemoSet load(const std::filesystem::path& root);

  // A set built from demos already in memory (their frame 0 must have images); dirs are empty.
  static DemoSet fromDemonstrations(std::vector<Demonstration> demos);

  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  const DemoSetEntry& operator[](std::size_t i) const { return entries_.at(i); }
  const std::vector<DemoSetEntry>& entries() const { return entries_; }

  // Index of the demo with this name, if any.
  std::optional<std::size_t> find(const std::string& name) const;

  // The whole demo i with all its images, read from its folder (or the in-memory copy for a set
  // built with fromDemonstrations, whose images are all kept).
  Demonstration loadFull(std::size_t i) const;

 private:
  std::vector<DemoSetEntry> entries_;
  std::vector<Demonstration> in_memory_;  // full demos of fromDemonstrations, else empty
};

}  // namespace servotree::servo
