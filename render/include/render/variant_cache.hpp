/// @brief Bookkeeping of the volume pass's feature variants (march pipelines specialised for one
/// set of PTF features): which are built, still building or failed, and which to evict.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>

namespace wifixr::render {

/// Values built (in the background or in the frame) under a key, kept least-recently-used.
///
/// An entry is building (no value yet), built (holds the value) or failed (holds the build's
/// reason; not rebuilt while the entry is kept, so a variant that cannot be built costs one try).
/// At most `capacity` finished entries (built or failed) are kept: start() evicts the least
/// recently used finished entry first. Entries still building are never evicted (their builder
/// still reports to them) and do not count. `Value` is default-constructible and movable (a
/// DeviceHandle<VkPipeline>); an evicted value is handed back for the caller to destroy once no
/// frame in flight uses it. Not thread-safe: the owner holds its lock around every call.
template <typename Key, typename Value>
class VariantCache {
 public:
  enum class State { kBuilding, kBuilt, kFailed };
  struct Entry {
    State state = State::kBuilding;
    Value value{};               ///< kBuilt only
    std::string error;           ///< kFailed only: why the build failed
    std::uint64_t last_use = 0;  ///< the cache's clock when last used
  };

  explicit VariantCache(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}

  /// The entry for `key`, marked as just used; null when there is none (then start() it).
  Entry* use(const Key& key) {
    const auto it = entries_.find(key);
    if (it == entries_.end()) return nullptr;
    it->second.last_use = ++clock_;
    return &it->second;
  }

  /// The entry for `key` without marking it used (queries, tests); null when there is none.
  [[nodiscard]] const Entry* find(const Key& key) const {
    const auto it = entries_.find(key);
    return it == entries_.end() ? nullptr : &it->second;
  }

  /// Adds `key` as building (it must not be there). Returns the value of the built entry evicted
  /// to keep `capacity` (nullopt when none was, or when the evicted entry had failed).
  std::optional<Value> start(const Key& key) {
    std::optional<Value> evicted;
    if (finished() >= capacity_) {
      auto oldest = entries_.end();
      for (auto it = entries_.begin(); it != entries_.end(); ++it) {
        if (it->second.state == State::kBuilding) continue;
        if (oldest == entries_.end() || it->second.last_use < oldest->second.last_use) oldest = it;
      }
      if (oldest->second.state == State::kBuilt) evicted = std::move(oldest->second.value);
      entries_.erase(oldest);
    }
    entries_[key].last_use = ++clock_;
    return evicted;
  }

  /// The build of `key` succeeded. Ignored when `key` is not building.
  void finish(const Key& key, Value value) {
    if (Entry* e = building(key)) {
      e->state = State::kBuilt;
      e->value = std::move(value);
    }
  }

  /// The build of `key` failed for `reason`. Ignored when `key` is not building.
  void fail(const Key& key, std::string reason) {
    if (Entry* e = building(key)) {
      e->state = State::kFailed;
      e->error = std::move(reason);
    }
  }

  /// Entries in `state`.
  [[nodiscard]] std::size_t count(State state) const {
    return static_cast<std::size_t>(std::count_if(entries_.begin(), entries_.end(),
                                                  [&](const auto& kv) { return kv.second.state == state; }));
  }
  /// All entries, building ones included.
  [[nodiscard]] std::size_t size() const { return entries_.size(); }

 private:
  [[nodiscard]] std::size_t finished() const { return entries_.size() - count(State::kBuilding); }
  Entry* building(const Key& key) {
    const auto it = entries_.find(key);
    return it != entries_.end() && it->second.state == State::kBuilding ? &it->second : nullptr;
  }

  std::size_t capacity_;
  std::uint64_t clock_ = 0;
  std::map<Key, Entry> entries_;
};

}  // namespace wifixr::render
