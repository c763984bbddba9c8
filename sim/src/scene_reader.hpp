// The scene loader's JSON reading (internal to sim/): every error names the file and the field
// ("scenes/x.json: blocks[1].mass_kg: ..."), and a field the format does not know gets the nearest
// known name. Shared by scene.cpp and the variations (variations.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "servotree/sim/scene.hpp"

namespace servotree::sim::detail {

using nlohmann::json;

// Levenshtein distance: how many one-character edits turn a into b.
inline std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t k = 0; k <= b.size(); ++k) row[k] = k;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t k = 1; k <= b.size(); ++k) {
      const std::size_t up = row[k];
      row[k] = std::min({row[k] + 1, row[k - 1] + 1, diagonal + (a[i - 1] == b[k - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// "unknown field (did you mean 'x'?)" when `key` is a near miss (a typo, not a different word)
// of one of `known`, else the list of known names after `what`.
inline std::string unknownNameMessage(const std::string& what, const std::string& key,
                                      const std::vector<std::string>& known) {
  if (known.empty()) return what + " (this object takes no fields)";
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const std::string& k : known) {
    const std::size_t d = editDistance(key, k);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  if (!best.empty() && best_distance <= std::max<std::size_t>(2, key.size() / 3))
    return what + " (did you mean '" + best + "'?)";
  std::string text = what + " (known:";
  for (const std::string& k : known) text += " " + k;
  return text + ")";
}

// Reads fields of one JSON object, naming "file: path.field" in every error.
class Reader {
 public:
  Reader(const json& j, std::string source, std::string path)
      : j_(j), source_(std::move(source)), path_(std::move(path)) {
    if (!j_.is_object()) fail("", "expected an object");
  }

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    std::string where = path_;
    if (!field.empty()) where += (where.empty() ? "" : ".") + field;
    throw SceneError(source_ + ": " + (where.empty() ? "" : where + ": ") + what);
  }

  bool has(const char* f) const { return j_.contains(f); }

  /// Fails on a field not in `known`, suggesting the nearest known name: a misspelt field
  /// would otherwise be ignored silently and its default used.
  void only(std::initializer_list<const char*> known) const { onlyOf(std::vector<const char*>(known)); }
  void onlyOf(const std::vector<const char*>& known) const {
    const std::vector<std::string> names(known.begin(), known.end());
    for (const auto& item : j_.items())
      if (std::find(names.begin(), names.end(), item.key()) == names.end())
        fail(item.key(), unknownNameMessage("unknown field", item.key(), names));
  }
  const json& raw(const char* f) const { return j_.at(f); }
  const json& json_value() const { return j_; }
  std::string childPath(const std::string& f) const { return path_.empty() ? f : path_ + "." + f; }
  const std::string& source() const { return source_; }

  Reader child(const char* f) const {
    if (!j_.contains(f)) fail(f, "missing");
    if (!j_.at(f).is_object()) fail(f, "expected an object");
    return Reader(j_.at(f), source_, childPath(f));
  }

  double number(const char* f, double fallback, double lo = -INFINITY, double hi = INFINITY,
                bool required = false) const {
    if (!j_.contains(f)) {
      if (required) fail(f, "missing");
      return fallback;
    }
    const json& v = j_.at(f);
    if (!v.is_number()) fail(f, "expected a number, got " + v.dump());
    const double x = v.get<double>();
    if (!(x >= lo && x <= hi)) {
      std::ostringstream s;
      s << "expected a number in [" << lo << ", " << hi << "], got " << x;
      fail(f, s.str());
    }
    return x;
  }
  double positive(const char* f, double fallback, bool required = false) const {
    const double x = number(f, fallback, -INFINITY, INFINITY, required);
    if (!(x > 0)) fail(f, "expected a number > 0, got " + j_.at(f).dump());
    return x;
  }
  std::string text(const char* f, const std::string& fallback, bool required = false) const {
    if (!j_.contains(f)) {
      if (required) fail(f, "missing");
      return fallback;
    }
    if (!j_.at(f).is_string()) fail(f, "expected a string, got " + j_.at(f).dump());
    return j_.at(f).get<std::string>();
  }
  template <int N>
  Eigen::Matrix<double, N, 1> vec(const char* f, const Eigen::Matrix<double, N, 1>& fallback,
                                  bool required = false) const {
    if (!j_.contains(f)) {
      if (required) fail(f, "missing");
      return fallback;
    }
    const json& v = j_.at(f);
    if (!v.is_array() || v.size() != N) fail(f, "expected an array of " + std::to_string(N) + " numbers");
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i) {
      if (!v[i].is_number()) fail(f, "element " + std::to_string(i) + " is not a number");
      out[i] = v[i].get<double>();
    }
    return out;
  }
  Eigen::Vector2d range(const char* f, const Eigen::Vector2d& fallback) const {
    Eigen::Vector2d r = vec<2>(f, fallback);
    if (r[0] > r[1]) fail(f, "range minimum exceeds maximum");
    return r;
  }

 private:
  const json& j_;
  std::string source_;
  std::string path_;
};

/// The scene file's "variations" object (variations.cpp): one entry per variation name, each an
/// object with an optional "strength" in [0, 1] and, where it applies, "block" (one of `blocks`).
std::vector<VariationSpec> readVariations(const Reader& variations, const std::vector<BlockSpec>& blocks);

}  // namespace servotree::sim::detail
