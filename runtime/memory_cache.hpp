// The in-memory cache: node key -> outputs, least recently used evicted
// first once the byte budget is exceeded. Thread-safe. It lives as long as
// the Runtime, so a host application rerunning a pipeline reuses it.
#pragma once
#include <list>
#include <map>
#include <memory>
#include <mutex>

#include "pcflow/runtime/cached_outputs.hpp"

namespace pcflow {

class MemoryCache {
 public:
  explicit MemoryCache(std::size_t byteBudget) : budget_(byteBudget) {}

  std::shared_ptr<const CachedOutputs> find(const Digest& key);
  void insert(const Digest& key, std::shared_ptr<const CachedOutputs> outputs);
  void clear();
  std::size_t bytes() const;
  std::size_t entries() const;
  void setBudget(std::size_t byteBudget);

 private:
  void evict();  // holds mutex_
  struct Entry {
    std::shared_ptr<const CachedOutputs> outputs;
    std::size_t bytes;
    std::list<Digest>::iterator recency;
  };
  mutable std::mutex mutex_;
  std::size_t budget_;
  std::size_t bytes_ = 0;
  std::map<Digest, Entry> entries_;
  std::list<Digest> recency_;  // most recent first
};

}  // namespace pcflow
