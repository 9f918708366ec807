// The on-disk content store: one entry file per node key describing the
// node's outputs, and their large arrays (positions, columns, neighbor
// lists) as blobs named by their content's digest, so that an array shared by
// several outputs is stored once. Both live under a folder namespaced by the
// cache format version and the build fingerprint. Writes are atomic (temp
// file + rename); every payload carries a checksum and every blob is checked
// against its name, and an entry that cannot be read back in full is a miss
// that gets replaced — never a crash.
#pragma once
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pcflow/graph/registry.hpp"
#include "pcflow/runtime/cached_outputs.hpp"

namespace pcflow {

// $XDG_CACHE_HOME/pcflow, else ~/.cache/pcflow.
std::filesystem::path defaultCacheDir();

class DiskCache {
 public:
  explicit DiskCache(std::filesystem::path root);

  const std::filesystem::path& root() const { return root_; }
  // root/v4-<build fingerprint>: the only folder this build reads or writes.
  const std::filesystem::path& namespaceDir() const { return namespace_; }

  // The entry for `key`, or null. Reads the header only: each value is read
  // when first asked for (CorruptData then if its payload is damaged; the
  // entry is removed). `problem` says why an entry that existed was not
  // usable (it is removed).
  std::shared_ptr<const CachedOutputs> load(const Digest& key, const Registry& types,
                                            std::string* problem = nullptr) const;
  void store(const Digest& key, const CachedOutputs& outputs) const;
  std::filesystem::path entryPath(const Digest& key) const;
  std::filesystem::path blobPath(const Digest& digest) const;

  struct Entry {
    std::string key;
    std::string nodeType;
    std::string nodeId;
    std::uintmax_t bytes = 0;  // the entry file's own
    std::vector<BlobRef> blobs;  // what it refers to (a shared blob once per reference)
    std::filesystem::file_time_type lastUsed;
    std::filesystem::path path;
  };
  std::vector<Entry> entries() const;  // of this build's namespace, most recently used first

  struct Blob {
    Digest digest;
    std::uintmax_t bytes = 0;
    std::filesystem::file_time_type lastWritten;  // or last referred to by a new entry
    std::filesystem::path path;
  };
  std::vector<Blob> blobs() const;  // of this build's namespace

  struct Stats {
    std::size_t entries = 0;
    std::uintmax_t entryBytes = 0;
    std::size_t blobs = 0;
    std::uintmax_t blobBytes = 0;           // distinct: each blob is stored once
    std::uintmax_t referencedBlobBytes = 0;  // what the entries refer to, shared blobs counted each time
    std::size_t staleNamespaces = 0;  // written by other builds: never read, removed by gc
    std::uintmax_t staleBytes = 0;
  };
  Stats stats() const;

  struct GcResult {
    std::size_t removedEntries = 0;
    std::size_t removedBlobs = 0;
    std::uintmax_t freedBytes = 0;
    std::vector<std::string> failures;  // "path: reason" for each file that could not be removed
  };
  // Removes other builds' namespaces, leftover temp files, entries unused for
  // longer than maxAge, then the least recently used until at most maxBytes
  // remain (entries and the blobs they refer to), each blob with the last
  // entry that refers to it; then blobs no entry refers to, once they are
  // ten minutes old (younger ones may be another process's entry in the
  // making).
  GcResult gc(std::optional<std::uintmax_t> maxBytes, std::optional<std::chrono::seconds> maxAge) const;
  // The cap a run keeps (RuntimeOptions::cacheMaxBytes): removes this build's
  // least recently used entries, and their blobs, until at most maxBytes remain.
  GcResult evict(std::uintmax_t maxBytes) const;
  // Removes every pcflow cache folder under root.
  GcResult clear() const;

 private:
  void removeUnused(std::optional<std::uintmax_t> maxBytes, std::optional<std::chrono::seconds> maxAge,
                    GcResult& result) const;
  std::filesystem::path root_;
  std::filesystem::path namespace_;
};

}  // namespace pcflow
