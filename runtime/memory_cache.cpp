#include "pcflow/runtime/memory_cache.hpp"

namespace pcflow {

std::shared_ptr<const CachedOutputs> MemoryCache::find(const Digest& key) {
  std::lock_guard lock(mutex_);
  auto found = entries_.find(key);
  if (found == entries_.end()) return nullptr;
  recency_.splice(recency_.begin(), recency_, found->second.recency);
  return found->second.outputs;
}

void MemoryCache::insert(const Digest& key, std::shared_ptr<const CachedOutputs> outputs) {
  const std::size_t size = outputs->byteSize();
  std::lock_guard lock(mutex_);
  if (auto found = entries_.find(key); found != entries_.end()) {
    bytes_ -= found->second.bytes;
    recency_.erase(found->second.recency);
    entries_.erase(found);
  }
  if (size > budget_) return;  // would evict everything else and itself
  recency_.push_front(key);
  entries_[key] = {std::move(outputs), size, recency_.begin()};
  bytes_ += size;
  evict();
}

void MemoryCache::evict() {
  while (bytes_ > budget_ && !recency_.empty()) {
    auto found = entries_.find(recency_.back());
    bytes_ -= found->second.bytes;
    entries_.erase(found);
    recency_.pop_back();
  }
}

void MemoryCache::clear() {
  std::lock_guard lock(mutex_);
  entries_.clear();
  recency_.clear();
  bytes_ = 0;
}

std::size_t MemoryCache::bytes() const {
  std::lock_guard lock(mutex_);
  return bytes_;
}

std::size_t MemoryCache::entries() const {
  std::lock_guard lock(mutex_);
  return entries_.size();
}

void MemoryCache::setBudget(std::size_t byteBudget) {
  std::lock_guard lock(mutex_);
  budget_ = byteBudget;
  evict();
}

}  // namespace pcflow
