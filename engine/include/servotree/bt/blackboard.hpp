// The blackboard: named, typed values shared by the nodes of a tree.
// Every SubTree instance has its own blackboard whose parent is its caller's; keys reach the
// parent only through remapping (<SubTree ID="X" goal="{target}"/>) or _autoremap="true".
// A key written "@key" always means the root blackboard of the tree.
// Thread-safety: entries may be read and written from several threads.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "servotree/bt/any.hpp"
#include "servotree/bt/ports.hpp"

namespace servotree::bt {

class Blackboard : public std::enable_shared_from_this<Blackboard> {
 public:
  using Ptr = std::shared_ptr<Blackboard>;

  /// One value with its declared type; sequence_id counts the writes.
  struct Entry {
    Any value;
    TypeInfo info;
    std::uint64_t sequence_id = 0;
    std::chrono::steady_clock::time_point stamp;
    mutable std::mutex mutex;
    explicit Entry(TypeInfo type) : info(std::move(type)) {}
  };

  /// A blackboard; with a parent it is the scope of one SubTree instance.
  static Ptr create(const Ptr& parent = {});

  Ptr parent() const { return parent_.lock(); }
  /// The outermost blackboard (this one if it has no parent).
  Ptr root();

  /// The entry for `key`, following '@', remappings and autoremap; null if there is none.
  std::shared_ptr<Entry> getEntry(std::string_view key);

  /// The entry for `key`, created (where remapping says it lives) with `type` if absent.
  /// Throws LogicError if it exists with another strong type.
  std::shared_ptr<Entry> createEntry(std::string_view key, const TypeInfo& type);

  /// The value of `key` read as T, or an error saying why not.
  template <typename T>
  Expected<T> tryGet(std::string_view key);
  /// As tryGet, throwing RuntimeError.
  template <typename T>
  T get(std::string_view key) {
    return tryGet<T>(key).value();
  }
  /// The value of `key` as stored, empty if there is none.
  Any getAny(std::string_view key);

  /// Writes `value` at `key`, creating the entry if needed. An entry that has a strong type
  /// keeps it: a value of another type is converted (from text, or a number that fits) or
  /// rejected with LogicError.
  template <typename T>
  void set(std::string_view key, const T& value) {
    if constexpr (std::is_convertible_v<T, std::string_view>)
      setAny(key, Any(std::string(std::string_view(value))), TypeInfo());
    else
      setAny(key, Any(value), std::is_same_v<T, Any> ? TypeInfo() : TypeInfo::create<T>());
  }
  /// Writes an Any; `type_if_new` is the type a new entry gets.
  void setAny(std::string_view key, Any value, const TypeInfo& type_if_new = TypeInfo());

  /// Removes `key` from the blackboard that holds it. No effect if absent.
  void unset(std::string_view key);

  /// Inside a SubTree instance: `internal` means `external` in the parent blackboard.
  void addSubtreeRemapping(std::string internal, std::string external);
  /// Inside a SubTree instance: keys not found here are looked up in the parent (except
  /// those starting with '_', which stay private to the subtree).
  void enableAutoRemapping(bool enabled) { autoremapping_ = enabled; }

  /// Keys held by this blackboard itself, sorted.
  std::vector<std::string> getKeys() const;

  /// A JSON object of this blackboard's own keys and values.
  std::string toJson() const;

 private:
  explicit Blackboard(const Ptr& parent) : parent_(parent) {}
  /// Where `key` lives if it is not here: the parent and the key there, or null.
  std::pair<Ptr, std::string> redirect(std::string_view key) const;

  mutable std::mutex storage_mutex_;
  std::map<std::string, std::shared_ptr<Entry>, std::less<>> storage_;
  std::map<std::string, std::string, std::less<>> internal_to_external_;
  std::weak_ptr<Blackboard> parent_;
  bool autoremapping_ = false;
};

template <typename T>
Expected<T> Blackboard::tryGet(std::string_view key) {
  auto entry = getEntry(key);
  if (!entry) return unexpected("blackboard has no entry '" + std::string(key) + "'");
  std::lock_guard<std::mutex> lock(entry->mutex);
  if (entry->value.empty()) return unexpected("blackboard entry '" + std::string(key) + "' has no value yet");
  auto value = entry->value.tryCast<T>();
  if (!value) return unexpected("blackboard entry '" + std::string(key) + "': " + value.error());
  return value;
}

/// A JSON text for one value: numbers, booleans, strings, vectors of those; other types
/// are written as a string naming the type.
std::string toJson(const Any& value);

}  // namespace servotree::bt
