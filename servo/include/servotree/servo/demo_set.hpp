// A set of demonstrations: a folder whose sub-folders are demo folders (demo.json + images).
// Loads every manifest and only the first frame of each demo (what selection compares against by
// default), with the first frame's flow-ready grey image cached; other frames (e.g. the first
// frame of a part) and full demos are read on demand.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "servotree/servo/demo.hpp"
#include "servotree/servo/demo_keyframe.hpp"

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
  // The demo folders load() reads, in name order, without reading them. Throws DemoFormatError
  // if `root` is not a folder; the list may be empty.
  static std::vector<std::filesystem::path> folders(const std::filesystem::path& root);

  // A set built from demos already in memory (their frame 0 must have images); dirs are empty.
  static DemoSet fromDemonstrations(std::vector<Demonstration> demos);

  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  const DemoSetEntry& operator[](std::size_t i) const { return entries_.at(i); }
  const std::vector<DemoSetEntry>& entries() const { return entries_; }

  // Index of the demo with this name, if any.
  std::optional<std::size_t> find(const std::string& name) const;

  // The distinct target objects and parts (DemoFrame::part, empty ones skipped) of the set, in
  // order of first appearance; for filters and their error messages.
  std::vector<std::string> objects() const;
  std::vector<std::string> parts() const;

  // The first frame of demo i whose part is `part`, if the demo has that part.
  std::optional<std::size_t> partStart(std::size_t i, const std::string& part) const;

  // Frame `frame` of demo i as a selection / servo target. Frame 0 uses the images and grey
  // image cached at load; any other frame's images are read from the demo folder (or the
  // in-memory copy) on first use and kept, so later calls cost nothing. Throws std::out_of_range
  // for a bad index, DemoFormatError if the folder's images are malformed and
  // std::invalid_argument if an in-memory frame has no valid images.
  // Not thread-safe: filling the cache mutates the set, so callers sharing one set between
  // threads must serialise calls (rankDemonstrations calls this).
  DemoKeyframe target(std::size_t i, std::size_t frame) const;

  // The whole demo i with all its images, read from its folder (or the in-memory copy for a set
  // built with fromDemonstrations, whose images are all kept).
  Demonstration loadFull(std::size_t i) const;

 private:
  std::vector<DemoSetEntry> entries_;
  std::vector<Demonstration> in_memory_;  // full demos of fromDemonstrations, else empty
  mutable std::map<std::pair<std::size_t, std::size_t>, DemoKeyframe> targets_;  // (demo, frame)
};

}  // namespace servotree::servo
