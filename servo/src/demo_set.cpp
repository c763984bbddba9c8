#include "servotree/servo/demo_set.hpp"

#include <algorithm>
#include <stdexcept>

#include "demo_manifest.hpp"
#include "servotree/servo/flow_image.hpp"

namespace servotree::servo {

namespace fs = std::filesystem;

std::vector<fs::path> DemoSet::folders(const fs::path& root) {
  std::error_code ec;
  if (!fs::is_directory(root, ec))
    throw DemoFormatError("demo set '" + root.string() + "': is not a folder");
  std::vector<fs::path> dirs;
  for (const fs::directory_entry& entry : fs::directory_iterator(root)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name.empty() || name[0] == '.') continue;
    dirs.push_back(entry.path());
  }
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

DemoSet DemoSet::load(const fs::path& root) {
  const std::vector<fs::path> dirs = folders(root);
  if (dirs.empty())
    throw DemoFormatError("demo set '" + root.string() + "': holds no demo folder");
  DemoSet set;
  for (const fs::path& dir : dirs) {
    DemoSetEntry entry;
    entry.dir = dir;
    entry.demo = loadDemonstrationManifest(dir);
    loadDemoFrameImages(dir, entry.demo, 0);
    entry.first_gray = flowInputGray(entry.demo.frames[0].rgb);
    set.entries_.push_back(std::move(entry));
  }
  return set;
}

DemoSet DemoSet::fromDemonstrations(std::vector<Demonstration> demos) {
  DemoSet set;
  for (std::size_t i = 0; i < demos.size(); ++i) {
    const Demonstration& demo = demos[i];
    const std::string where = demo.name.empty() ? "#" + std::to_string(i) : demo.name;
    if (demo.frames.empty()) throw DemoFormatError(detail::demoErrorPrefix(where) + "has no frames");
    if (demo.frames[0].rgb.type() != CV_8UC3)
      throw DemoFormatError(detail::demoErrorPrefix(where, 0) + "rgb image is missing or not 8-bit RGB");
    DemoSetEntry entry;
    entry.demo = demo;
    // Keep only frame 0's images in the entry, as load() does.
    for (std::size_t f = 1; f < entry.demo.frames.size(); ++f) {
      entry.demo.frames[f].rgb.release();
      entry.demo.frames[f].depth_m.release();
      entry.demo.frames[f].mask.release();
    }
    entry.first_gray = flowInputGray(entry.demo.frames[0].rgb);
    set.entries_.push_back(std::move(entry));
  }
  set.in_memory_ = std::move(demos);
  return set;
}

std::optional<std::size_t> DemoSet::find(const std::string& name) const {
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].demo.name == name) return i;
  return std::nullopt;
}

namespace {

void addUnique(std::vector<std::string>& list, const std::string& value) {
  if (!value.empty() && std::find(list.begin(), list.end(), value) == list.end()) list.push_back(value);
}

}  // namespace

std::vector<std::string> DemoSet::objects() const {
  std::vector<std::string> out;
  for (const DemoSetEntry& e : entries_) addUnique(out, e.demo.target_object);
  return out;
}

std::vector<std::string> DemoSet::parts() const {
  std::vector<std::string> out;
  for (const DemoSetEntry& e : entries_)
    for (const DemoFrame& f : e.demo.frames) addUnique(out, f.part);
  return out;
}

std::optional<std::size_t> DemoSet::partStart(std::size_t i, const std::string& part) const {
  const std::vector<DemoFrame>& frames = entries_.at(i).demo.frames;
  for (std::size_t f = 0; f < frames.size(); ++f)
    if (frames[f].part == part) return f;
  return std::nullopt;
}

DemoKeyframe DemoSet::target(std::size_t i, std::size_t frame) const {
  if (i >= entries_.size())
    throw std::out_of_range("DemoSet::target: index " + std::to_string(i) + " but the set has " +
                            std::to_string(entries_.size()) + " demos");
  const DemoSetEntry& entry = entries_[i];
  if (frame >= entry.demo.frames.size())
    throw std::out_of_range("DemoSet::target: demo '" + entry.demo.name + "' has " +
                            std::to_string(entry.demo.frames.size()) + " frames, asked for frame " + std::to_string(frame));
  const auto key = std::make_pair(i, frame);
  if (const auto it = targets_.find(key); it != targets_.end()) return it->second;
  DemoKeyframe k;
  if (frame == 0) {
    k = DemoKeyframe::fromDemo(entry.demo, 0, entry.first_gray);
  } else if (!in_memory_.empty()) {
    k = DemoKeyframe::fromDemo(in_memory_[i], frame);
  } else {
    // A metadata-only copy: the entry keeps holding only frame 0's images, the cache owns the rest.
    Demonstration one = entry.demo;
    loadDemoFrameImages(entry.dir, one, frame);
    k = DemoKeyframe::fromDemo(one, frame);
  }
  return targets_.emplace(key, std::move(k)).first->second;
}

Demonstration DemoSet::loadFull(std::size_t i) const {
  if (i >= entries_.size())
    throw std::out_of_range("DemoSet::loadFull: index " + std::to_string(i) + " but the set has " +
                            std::to_string(entries_.size()) + " demos");
  if (!in_memory_.empty()) return in_memory_[i];
  return loadDemonstration(entries_[i].dir);
}

}  // namespace servotree::servo
