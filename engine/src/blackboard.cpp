// Blackboard storage, scoping (remapping, autoremap, '@' root keys) and typed writes.
#include "servotree/bt/blackboard.hpp"

#include <cmath>
#include <cstdint>

#include "servotree/util/json_text.hpp"

namespace servotree::bt {
namespace {

bool isPrivateKey(std::string_view key) { return !key.empty() && key.front() == '_'; }

template <typename T>
bool tryNumberAs(std::type_index target, const Any& value, Any& out, std::string& error) {
  if (target != typeid(T)) return false;
  auto converted = value.tryCast<T>();
  if (converted) out = Any(converted.value());
  else error = converted.error();
  return true;
}

/// A number re-typed as the arithmetic type `target`, if it fits; an error otherwise.
Expected<Any> numberAsType(std::type_index target, const Any& value) {
  Any out;
  std::string error = "not an arithmetic type";
  const bool matched =
      tryNumberAs<bool>(target, value, out, error) || tryNumberAs<char>(target, value, out, error) ||
      tryNumberAs<signed char>(target, value, out, error) ||
      tryNumberAs<unsigned char>(target, value, out, error) ||
      tryNumberAs<short>(target, value, out, error) ||
      tryNumberAs<unsigned short>(target, value, out, error) ||
      tryNumberAs<int>(target, value, out, error) || tryNumberAs<unsigned>(target, value, out, error) ||
      tryNumberAs<long>(target, value, out, error) ||
      tryNumberAs<unsigned long>(target, value, out, error) ||
      tryNumberAs<long long>(target, value, out, error) ||
      tryNumberAs<unsigned long long>(target, value, out, error) ||
      tryNumberAs<float>(target, value, out, error) || tryNumberAs<double>(target, value, out, error);
  if (matched && !out.empty()) return out;
  return unexpected(error);
}

/// The value to store in a strongly typed entry, converted if it can be; else LogicError.
Any conformToEntry(std::string_view key, const Blackboard::Entry& entry, Any value) {
  if (value.type() == entry.info.type()) return value;
  std::string why;
  if (value.isString()) {
    try {
      Any parsed = entry.info.parseString(value.stringValue());
      if (!parsed.empty()) return parsed;
      why = "no conversion from text";
    } catch (const std::exception& e) {
      why = e.what();
    }
  } else if (value.isNumber()) {
    auto converted = numberAsType(entry.info.type(), value);
    if (converted) return std::move(converted).value();
    why = converted.error();
  }
  throw LogicError("blackboard entry '" + std::string(key) + "' has type " + entry.info.typeName() +
                   "; cannot store a " + value.typeName() + " in it" + (why.empty() ? "" : " (" + why + ")"));
}

}  // namespace

Blackboard::Ptr Blackboard::create(const Ptr& parent) { return Ptr(new Blackboard(parent)); }

Blackboard::Ptr Blackboard::root() {
  Ptr current = shared_from_this();
  while (Ptr up = current->parent()) current = up;
  return current;
}

std::pair<Blackboard::Ptr, std::string> Blackboard::redirect(std::string_view key) const {
  Ptr parent = parent_.lock();
  if (!parent) return {nullptr, {}};
  if (auto it = internal_to_external_.find(key); it != internal_to_external_.end()) return {parent, it->second};
  if (autoremapping_ && !isPrivateKey(key)) return {parent, std::string(key)};
  return {nullptr, {}};
}

std::shared_ptr<Blackboard::Entry> Blackboard::getEntry(std::string_view key) {
  if (!key.empty() && key.front() == '@') return root()->getEntry(key.substr(1));
  {
    std::lock_guard<std::mutex> lock(storage_mutex_);
    if (auto it = storage_.find(key); it != storage_.end()) return it->second;
  }
  auto [parent, parent_key] = redirect(key);
  return parent ? parent->getEntry(parent_key) : nullptr;
}

std::shared_ptr<Blackboard::Entry> Blackboard::createEntry(std::string_view key, const TypeInfo& type) {
  if (!key.empty() && key.front() == '@') return root()->createEntry(key.substr(1), type);
  {
    std::lock_guard<std::mutex> lock(storage_mutex_);
    if (auto it = storage_.find(key); it != storage_.end()) {
      const TypeInfo& previous = it->second->info;
      if (previous.isStronglyTyped() && type.isStronglyTyped() && previous.type() != type.type()) {
        throw LogicError("blackboard entry '" + std::string(key) + "' was declared with type " +
                         previous.typeName() + " and is now used as " + type.typeName());
      }
      if (!previous.isStronglyTyped() && type.isStronglyTyped()) it->second->info = type;
      return it->second;
    }
  }
  auto [parent, parent_key] = redirect(key);
  if (parent) return parent->createEntry(parent_key, type);
  std::lock_guard<std::mutex> lock(storage_mutex_);
  auto entry = std::make_shared<Entry>(type);
  storage_.emplace(std::string(key), entry);
  return entry;
}

Any Blackboard::getAny(std::string_view key) {
  auto entry = getEntry(key);
  if (!entry) return {};
  std::lock_guard<std::mutex> lock(entry->mutex);
  return entry->value;
}

void Blackboard::setAny(std::string_view key, Any value, const TypeInfo& type_if_new) {
  auto entry = getEntry(key);
  if (!entry) entry = createEntry(key, value.isString() ? TypeInfo() : type_if_new);
  std::lock_guard<std::mutex> lock(entry->mutex);
  entry->value = entry->info.isStronglyTyped() ? conformToEntry(key, *entry, std::move(value)) : std::move(value);
  entry->sequence_id++;
  entry->stamp = std::chrono::steady_clock::now();
}

void Blackboard::unset(std::string_view key) {
  if (!key.empty() && key.front() == '@') return root()->unset(key.substr(1));
  {
    std::lock_guard<std::mutex> lock(storage_mutex_);
    if (auto it = storage_.find(key); it != storage_.end()) {
      storage_.erase(it);
      return;
    }
  }
  auto [parent, parent_key] = redirect(key);
  if (parent) parent->unset(parent_key);
}

void Blackboard::addSubtreeRemapping(std::string internal, std::string external) {
  internal_to_external_[std::move(internal)] = std::move(external);
}

std::vector<std::string> Blackboard::getKeys() const {
  std::lock_guard<std::mutex> lock(storage_mutex_);
  std::vector<std::string> keys;
  keys.reserve(storage_.size());
  for (const auto& [key, entry] : storage_) keys.push_back(key);
  return keys;
}

std::string Blackboard::toJson() const {
  std::vector<std::pair<std::string, std::shared_ptr<Entry>>> entries;
  {
    std::lock_guard<std::mutex> lock(storage_mutex_);
    entries.assign(storage_.begin(), storage_.end());
  }
  std::string out = "{";
  bool first = true;
  for (const auto& [key, entry] : entries) {
    if (!first) out += ",";
    first = false;
    out += util::jsonString(key);
    out += ":";
    std::lock_guard<std::mutex> lock(entry->mutex);
    out += bt::toJson(entry->value);
  }
  return out + "}";
}

namespace {
template <typename T>
std::string jsonArray(const std::vector<T>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out += ",";
    out += toJson(Any(static_cast<T>(values[i])));
  }
  return out + "]";
}
}  // namespace

std::string toJson(const Any& value) {
  switch (value.kind()) {
    case Any::Kind::Empty: return "null";
    case Any::Kind::Integer:
      if (value.isBool()) return value.integerValue() ? "true" : "false";
      return std::to_string(value.integerValue());
    case Any::Kind::Real:
      return std::isfinite(value.realValue()) ? formatReal(value.realValue()) : "null";
    case Any::Kind::String: return util::jsonString(value.stringValue());
    case Any::Kind::Other:
      if (auto* v = value.castPtr<std::vector<int>>()) return jsonArray(*v);
      if (auto* v = value.castPtr<std::vector<double>>()) return jsonArray(*v);
      if (auto* v = value.castPtr<std::vector<std::string>>()) return jsonArray(*v);
      if (auto* v = value.castPtr<std::vector<bool>>()) {
        std::string out = "[";
        for (std::size_t i = 0; i < v->size(); ++i) out += std::string(i ? "," : "") + ((*v)[i] ? "true" : "false");
        return out + "]";
      }
      return util::jsonString("<" + value.typeName() + ">");
  }
  return "null";
}

}  // namespace servotree::bt
