#include "pcflow/runtime/disk_cache.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <regex>

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/runtime/build_info.hpp"
#include "pcflow/runtime/store_file.hpp"

namespace pcflow {
namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'P', 'C', 'F', 'L', 'O', 'W', 'C', '1'};
// The entry format's version: v2 added the node's warnings to the header,
// and the stat cache's lines their ctime and hash time; v3 each output's
// in-memory size, so a hit is known without reading its payloads; v4 keeps
// large arrays in content-addressed blobs that entries refer to.
constexpr const char* kNamespacePrefix = "v4-";
// An unreferenced blob younger than this may belong to an entry another
// process is about to store (it writes its blobs first), so gc leaves it.
constexpr auto kOrphanGrace = std::chrono::minutes(10);

fs::path blobFile(const fs::path& namespaceDir, const Digest& digest) {
  const std::string hex = digest.hex();
  return namespaceDir / "blobs" / hex.substr(0, 2) / hex;
}

// The store's blobs: namespace/blobs/ab/<32 hex digits>, each written
// atomically, once, and checked against its name whenever it is read.
class DiskBlobs final : public BlobStore {
 public:
  explicit DiskBlobs(fs::path namespaceDir) : namespace_(std::move(namespaceDir)) {}

  void put(const Digest& digest, const void* data, std::size_t size) const override {
    const fs::path path = blobFile(namespace_, digest);
    std::error_code error;
    if (isStoreFile(path) && fs::file_size(path, error) == size) {
      // a blob just referred to again is no orphan for a concurrent gc
      fs::last_write_time(path, fs::file_time_type::clock::now(), error);
      return;
    }
    // whatever else holds the name (a folder, a FIFO, a link to a device)
    // is no blob: the rename below cannot replace a folder
    if (fs::exists(fs::symlink_status(path, error)) && !fs::is_regular_file(fs::symlink_status(path, error)))
      fs::remove_all(path, error);
    fs::create_directories(path.parent_path());
    AtomicFile file(path, SpecialTarget::replace);
    file.stream().write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    file.commit();
  }
  void expect(const Digest& digest, std::size_t size) const override {
    const fs::path path = blobFile(namespace_, digest);
    std::error_code error;
    if (!isStoreFile(path)) throw problem(digest, "is missing or not a regular file");
    // the entry may be the one that is wrong: the blob stays (a store of
    // the right size replaces it anyway)
    if (fs::file_size(path, error) != size) throw problem(digest, "has another size than the entry says");
  }
  void get(const Digest& digest, void* into, std::size_t size) const override {
    std::ifstream in(blobFile(namespace_, digest), std::ios::binary);
    in.read(static_cast<char*>(into), static_cast<std::streamsize>(size));
    if (!in || in.gcount() != static_cast<std::streamsize>(size)) throw damaged(digest, "cannot be read");
    if (digestOf(into, size) != digest) throw damaged(digest, "fails its digest");
  }

 private:
  static CorruptData problem(const Digest& digest, const std::string& why) {
    return CorruptData("refers to blob " + digest.hex().substr(0, 12) + ", which " + why);
  }
  // A damaged or unreadable blob is removed, so that the producer's next
  // store writes it again (a store skips a name that is taken).
  CorruptData damaged(const Digest& digest, const std::string& why) const {
    std::error_code ignored;
    fs::remove(blobFile(namespace_, digest), ignored);
    return problem(digest, why);
  }
  fs::path namespace_;
};

// The header of the entry at `path`, checked; nullopt when damaged.
// `payloadStart` is where the payloads begin, `fileSize` the file's size.
std::optional<nlohmann::json> readHeader(const fs::path& path, std::uint64_t& payloadStart, std::uint64_t& fileSize) {
  if (!isStoreFile(path)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size < 0) return std::nullopt;
  fileSize = static_cast<std::uint64_t>(size);
  in.seekg(0);
  char magic[sizeof kMagic];
  std::uint64_t headerSize = 0;
  in.read(magic, sizeof magic);
  in.read(reinterpret_cast<char*>(&headerSize), sizeof headerSize);
  if (!in || std::memcmp(magic, kMagic, sizeof kMagic) != 0) return std::nullopt;
  const std::uint64_t headerStart = sizeof kMagic + sizeof headerSize;
  if (headerSize > fileSize - headerStart || fileSize - headerStart - headerSize < sizeof(std::uint64_t))
    return std::nullopt;
  std::string header(static_cast<std::size_t>(headerSize), '\0');
  std::uint64_t checksum = 0;
  in.read(header.data(), static_cast<std::streamsize>(headerSize));
  in.read(reinterpret_cast<char*>(&checksum), sizeof checksum);
  if (!in || checksum != checksum64(header.data(), header.size())) return std::nullopt;
  payloadStart = headerStart + headerSize + sizeof checksum;
  auto parsed = nlohmann::json::parse(header, nullptr, false);
  if (parsed.is_discarded() || !parsed.is_object()) return std::nullopt;
  return parsed;
}

// Where one output's payload lies in its entry file.
struct PayloadPlace {
  std::uint64_t offset = 0;
  std::uint64_t size = 0;
  std::uint64_t checksum = 0;
};

// Reads one payload back and deserialises it; CorruptData when it cannot.
Value readPayload(const fs::path& path, const PayloadPlace& place, const TypeInfo& type, const BlobStore& blobs) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(static_cast<std::size_t>(place.size), '\0');
  in.seekg(static_cast<std::streamoff>(place.offset));
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!in) throw CorruptData("is unreadable or truncated");
  if (checksum64(bytes.data(), bytes.size()) != place.checksum) throw CorruptData("has a payload that fails its checksum");
  ByteReader reader(bytes, &blobs);
  auto data = type.deserialize(reader);
  reader.expectEnd();
  return Value(type, std::move(data));
}

}  // namespace

fs::path defaultCacheDir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "pcflow";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "pcflow";
  return fs::temp_directory_path() / "pcflow-cache";
}

DiskCache::DiskCache(fs::path root)
    : root_(std::move(root)), namespace_(root_ / (kNamespacePrefix + buildFingerprint())) {}

fs::path DiskCache::entryPath(const Digest& key) const {
  const std::string hex = key.hex();
  return namespace_ / "objects" / hex.substr(0, 2) / (hex + ".entry");
}

std::shared_ptr<const CachedOutputs> DiskCache::load(const Digest& key, const Registry& types,
                                                     std::string* problem) const {
  const fs::path path = entryPath(key);
  std::error_code error;
  if (!fs::exists(path, error)) return nullptr;
  auto reject = [&](const std::string& why) -> std::shared_ptr<const CachedOutputs> {
    if (problem) *problem = "cache entry " + key.hex().substr(0, 12) + " " + why + "; recomputing";
    fs::remove(path, error);
    return nullptr;
  };
  std::uint64_t payloadStart = 0, fileSize = 0;
  const auto header = readHeader(path, payloadStart, fileSize);
  if (!header) return reject("has a damaged header");
  try {
    if (header->at("key").get<std::string>() != key.hex()) return reject("belongs to another key");
    auto outputs = std::make_shared<CachedOutputs>();
    outputs->nodeType = header->value("node_type", "");
    outputs->nodeId = header->value("node_id", "");
    std::map<std::string, PayloadPlace, std::less<>> places;
    std::uint64_t expectedEnd = payloadStart;
    for (const auto& output : header->at("outputs")) {
      const std::string port = output.at("port");
      const auto offset = output.at("offset").get<std::uint64_t>();
      const auto size = output.at("size").get<std::uint64_t>();
      if (offset != expectedEnd - payloadStart || size > fileSize - expectedEnd) return reject("is truncated");
      places[port] = {expectedEnd, size, output.at("checksum").get<std::uint64_t>()};
      expectedEnd += size;
      const TypeInfo* type = types.findValueType(output.at("type").get<std::string>());
      if (!type) return reject("holds an unknown value type");
      outputs->setStored(port, {type, Digest::fromHex(output.at("digest").get<std::string>()),
                                output.at("bytes").get<std::size_t>()});
    }
    if (expectedEnd != fileSize) return reject("has trailing bytes");
    for (const auto& note : header->value("notes", nlohmann::json::array()))
      outputs->notes.emplace_back(note.at(0).get<std::string>(), note.at(1).get<std::string>());
    for (const auto& warning : header->at("warnings")) outputs->warnings.push_back(warning.get<std::string>());
    for (const auto& file : header->at("files"))
      outputs->files.push_back({fs::path(file.at("path").get<std::string>()), file.at("size").get<std::uintmax_t>(),
                                Digest::fromHex(file.at("digest").get<std::string>())});
    // A payload found damaged when it is needed removes the entry, so the
    // node that recomputes it stores a good one.
    const std::string name = "cache entry " + key.hex().substr(0, 12);
    outputs->setLoader([path, name, places = std::move(places), blobs = DiskBlobs(namespace_)](
                           const std::string& port, const OutputInfo& info) {
      try {
        return readPayload(path, places.at(port), *info.type, blobs);
      } catch (const CorruptData& e) {
        std::error_code ignored;
        fs::remove(path, ignored);
        throw CorruptData(name + " " + e.what());
      }
    });
    fs::last_write_time(path, fs::file_time_type::clock::now(), error);  // recency for gc
    return outputs;
  } catch (const std::exception& e) {
    return reject(std::string("is inconsistent (") + e.what() + ")");
  }
}

void DiskCache::store(const Digest& key, const CachedOutputs& outputs) const {
  nlohmann::json header;
  header["key"] = key.hex();
  header["node_type"] = outputs.nodeType;
  header["node_id"] = outputs.nodeId;
  header["outputs"] = nlohmann::json::array();
  // The payloads are small skeletons: their large arrays go straight from
  // the values' memory into blobs.
  const DiskBlobs blobs(namespace_);
  std::string payloads;
  for (const auto& [port, info] : outputs.ports()) {
    ByteWriter writer(&blobs);
    const Value value = outputs.value(port);
    value.type().serialize(value.raw(), writer);
    const std::string& bytes = writer.bytes();
    nlohmann::json refs = nlohmann::json::array();
    for (const BlobRef& ref : writer.blobRefs()) refs.push_back({ref.digest.hex(), ref.size});
    header["outputs"].push_back({{"port", port},
                                 {"type", std::string(value.typeName())},
                                 {"digest", info.digest.hex()},
                                 {"bytes", info.bytes},
                                 {"offset", payloads.size()},
                                 {"size", bytes.size()},
                                 {"checksum", checksum64(bytes.data(), bytes.size())},
                                 {"blobs", std::move(refs)}});
    payloads += bytes;
  }
  header["notes"] = outputs.notes;
  header["warnings"] = outputs.warnings;
  header["files"] = nlohmann::json::array();
  for (const auto& file : outputs.files)
    header["files"].push_back({{"path", file.path.string()}, {"size", file.size}, {"digest", file.digest.hex()}});
  const std::string headerText = header.dump();
  const std::uint64_t headerSize = headerText.size();
  const std::uint64_t headerChecksum = checksum64(headerText.data(), headerText.size());

  const fs::path path = entryPath(key);
  fs::create_directories(path.parent_path());
  AtomicFile file(path, SpecialTarget::replace);
  std::ostream& out = file.stream();
  out.write(kMagic, sizeof kMagic);
  out.write(reinterpret_cast<const char*>(&headerSize), sizeof headerSize);
  out.write(headerText.data(), static_cast<std::streamsize>(headerText.size()));
  out.write(reinterpret_cast<const char*>(&headerChecksum), sizeof headerChecksum);
  out.write(payloads.data(), static_cast<std::streamsize>(payloads.size()));
  file.commit();
}

std::vector<DiskCache::Entry> DiskCache::entries() const {
  std::vector<Entry> result;
  std::error_code error;
  const fs::path objects = namespace_ / "objects";
  if (!fs::is_directory(objects, error)) return result;
  for (const auto& item : fs::recursive_directory_iterator(objects, error)) {
    if (!item.is_regular_file(error) || item.path().extension() != ".entry") continue;
    Entry entry;
    entry.path = item.path();
    entry.key = item.path().stem().string();
    entry.bytes = item.file_size(error);
    entry.lastUsed = item.last_write_time(error);
    // the header names the node and the blobs; a damaged one names nothing
    std::uint64_t payloadStart = 0, fileSize = 0;
    if (const auto header = readHeader(item.path(), payloadStart, fileSize)) {
      entry.nodeType = header->value("node_type", "");
      entry.nodeId = header->value("node_id", "");
      try {
        for (const auto& output : header->at("outputs"))
          for (const auto& ref : output.value("blobs", nlohmann::json::array()))
            entry.blobs.push_back({Digest::fromHex(ref.at(0).get<std::string>()), ref.at(1).get<std::uint64_t>()});
      } catch (const std::exception&) {
        entry.blobs.clear();
      }
    }
    result.push_back(std::move(entry));
  }
  std::sort(result.begin(), result.end(), [](const Entry& a, const Entry& b) {
    return a.lastUsed != b.lastUsed ? a.lastUsed > b.lastUsed : a.key < b.key;
  });
  return result;
}

std::vector<DiskCache::Blob> DiskCache::blobs() const {
  static const std::regex name("[0-9a-f]{32}");
  std::vector<Blob> result;
  std::error_code error;
  const fs::path folder = namespace_ / "blobs";
  if (!fs::is_directory(folder, error)) return result;
  for (const auto& item : fs::recursive_directory_iterator(folder, error)) {
    const std::string file = item.path().filename().string();
    if (!item.is_regular_file(error) || !std::regex_match(file, name)) continue;
    result.push_back({Digest::fromHex(file), item.file_size(error), item.last_write_time(error), item.path()});
  }
  return result;
}

fs::path DiskCache::blobPath(const Digest& digest) const { return blobFile(namespace_, digest); }

static std::uintmax_t folderBytes(const fs::path& folder) {
  std::uintmax_t bytes = 0;
  std::error_code error;
  for (const auto& item : fs::recursive_directory_iterator(folder, error))
    if (item.is_regular_file(error)) bytes += item.file_size(error);
  return bytes;
}

// pcflow's own folders under root: v<format>-<16 hex digits> namespaces, and
// nothing else, whatever else a user's --cache-dir holds.
static std::vector<fs::path> namespaces(const fs::path& root) {
  static const std::regex name("v[0-9]+-[0-9a-f]{16}");
  std::vector<fs::path> result;
  std::error_code error;
  if (!fs::is_directory(root, error)) return result;
  for (const auto& item : fs::directory_iterator(root, error))
    if (item.is_directory(error) && std::regex_match(item.path().filename().string(), name))
      result.push_back(item.path());
  return result;
}

// Removes `path`, counting it in `result` only if it went, and saying why
// not in `result.failures` otherwise.
static bool removeFile(const fs::path& path, std::uintmax_t bytes, DiskCache::GcResult& result) {
  std::error_code error;
  if (fs::remove(path, error)) {
    result.freedBytes += bytes;
    return true;
  }
  if (error) result.failures.push_back(path.string() + ": " + error.message());
  return false;
}

static void removeNamespace(const fs::path& folder, DiskCache::GcResult& result) {
  std::error_code error;
  std::vector<std::pair<fs::path, std::uintmax_t>> files;
  for (const auto& item : fs::recursive_directory_iterator(folder, error))
    if (!item.is_directory(error)) files.emplace_back(item.path(), item.is_regular_file(error) ? item.file_size(error) : 0);
  for (const auto& [path, bytes] : files) {
    if (!removeFile(path, bytes, result)) continue;
    if (path.extension() == ".entry")
      ++result.removedEntries;
    else if (path.parent_path().parent_path().filename() == "blobs")
      ++result.removedBlobs;
  }
  fs::remove_all(folder, error);
  if (error) result.failures.push_back(folder.string() + ": " + error.message());
}

DiskCache::Stats DiskCache::stats() const {
  Stats stats;
  for (const auto& entry : entries()) {
    ++stats.entries;
    stats.entryBytes += entry.bytes;
    for (const BlobRef& ref : entry.blobs) stats.referencedBlobBytes += ref.size;
  }
  for (const auto& blob : blobs()) {
    ++stats.blobs;
    stats.blobBytes += blob.bytes;
  }
  for (const auto& folder : namespaces(root_)) {
    if (folder == namespace_) continue;
    ++stats.staleNamespaces;
    stats.staleBytes += folderBytes(folder);
  }
  return stats;
}

DiskCache::GcResult DiskCache::gc(std::optional<std::uintmax_t> maxBytes,
                                  std::optional<std::chrono::seconds> maxAge) const {
  GcResult result;
  std::error_code error;
  for (const auto& folder : namespaces(root_))
    if (folder != namespace_) removeNamespace(folder, result);
  // temp files of writes that never committed (a killed process)
  const auto now = fs::file_time_type::clock::now();
  if (fs::is_directory(namespace_, error))
    for (const auto& item : fs::recursive_directory_iterator(namespace_, error))
      if (item.is_regular_file(error) && item.path().filename().string().find(".tmp-") != std::string::npos &&
          now - item.last_write_time(error) > std::chrono::hours(1))
        removeFile(item.path(), item.file_size(error), result);
  removeUnused(maxBytes, maxAge, result);
  return result;
}

DiskCache::GcResult DiskCache::evict(std::uintmax_t maxBytes) const {
  GcResult result;
  removeUnused(maxBytes, std::nullopt, result);
  return result;
}

void DiskCache::removeUnused(std::optional<std::uintmax_t> maxBytes, std::optional<std::chrono::seconds> maxAge,
                             GcResult& result) const {
  std::error_code error;
  const auto now = fs::file_time_type::clock::now();
  const auto kept = entries();  // most recent first
  std::map<Digest, Blob> stored;
  for (auto& blob : blobs()) stored.emplace(blob.digest, std::move(blob));
  // how many references each blob has from the entries kept so far
  std::map<Digest, std::size_t> references;
  for (const auto& entry : kept)
    for (const BlobRef& ref : entry.blobs) ++references[ref.digest];
  std::uintmax_t total = 0;
  for (const auto& entry : kept) total += entry.bytes;
  for (const auto& [digest, blob] : stored)
    if (references.count(digest)) total += blob.bytes;
  auto removeBlob = [&](const Blob& blob) {
    if (removeFile(blob.path, blob.bytes, result)) ++result.removedBlobs;
  };
  for (auto entry = kept.rbegin(); entry != kept.rend(); ++entry) {
    // in seconds: a huge maxAge must not overflow the clock's nanoseconds
    const bool tooOld = maxAge && std::chrono::duration_cast<std::chrono::seconds>(now - entry->lastUsed) > *maxAge;
    const bool overBudget = maxBytes && total > *maxBytes;
    if (!tooOld && !overBudget) continue;
    if (!removeFile(entry->path, entry->bytes, result)) continue;
    ++result.removedEntries;
    total -= entry->bytes;
    for (const BlobRef& ref : entry->blobs) {
      if (--references[ref.digest] != 0) continue;
      if (const auto blob = stored.find(ref.digest); blob != stored.end()) {
        total -= blob->second.bytes;
        removeBlob(blob->second);
      }
    }
  }
  // blobs no entry refers to: left by a run that stopped before it stored its entry
  for (const auto& [digest, blob] : stored)
    if (!references.count(digest) && now - blob.lastWritten > kOrphanGrace) removeBlob(blob);
}

DiskCache::GcResult DiskCache::clear() const {
  GcResult result;
  for (const auto& folder : namespaces(root_)) removeNamespace(folder, result);
  return result;
}

}  // namespace pcflow
