#include "pcflow/runtime/disk_cache.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <regex>

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/runtime/build_info.hpp"

namespace pcflow {
namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'P', 'C', 'F', 'L', 'O', 'W', 'C', '1'};
// The entry format's version: v2 added the node's warnings to the header,
// and the stat cache's lines their ctime and hash time; v3 each output's
// in-memory size, so a hit is known without reading its payloads.
constexpr const char* kNamespacePrefix = "v3-";

// The header of the entry at `path`, checked; nullopt when damaged.
// `payloadStart` is where the payloads begin, `fileSize` the file's size.
std::optional<nlohmann::json> readHeader(const fs::path& path, std::uint64_t& payloadStart, std::uint64_t& fileSize) {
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
Value readPayload(const fs::path& path, const PayloadPlace& place, const TypeInfo& type) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(static_cast<std::size_t>(place.size), '\0');
  in.seekg(static_cast<std::streamoff>(place.offset));
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!in) throw CorruptData("is unreadable or truncated");
  if (checksum64(bytes.data(), bytes.size()) != place.checksum) throw CorruptData("has a payload that fails its checksum");
  ByteReader reader(bytes);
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
    outputs->setLoader([path, name, places = std::move(places)](const std::string& port, const OutputInfo& info) {
      try {
        return readPayload(path, places.at(port), *info.type);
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
  std::string payloads;
  for (const auto& [port, info] : outputs.ports()) {
    ByteWriter writer;
    const Value value = outputs.value(port);
    value.type().serialize(value.raw(), writer);
    const std::string& bytes = writer.bytes();
    header["outputs"].push_back({{"port", port},
                                 {"type", std::string(value.typeName())},
                                 {"digest", info.digest.hex()},
                                 {"bytes", info.bytes},
                                 {"offset", payloads.size()},
                                 {"size", bytes.size()},
                                 {"checksum", checksum64(bytes.data(), bytes.size())}});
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
  AtomicFile file(path);
  std::ostream& out = file.stream();
  out.write(kMagic, sizeof kMagic);
  out.write(reinterpret_cast<const char*>(&headerSize), sizeof headerSize);
  out.write(headerText.data(), static_cast<std::streamsize>(headerText.size()));
  out.write(reinterpret_cast<const char*>(&headerChecksum), sizeof headerChecksum);
  out.write(payloads.data(), static_cast<std::streamsize>(payloads.size()));
  file.commit();
}

std::vector<DiskCache::Entry> DiskCache::entries() const { return list(true); }

std::vector<DiskCache::Entry> DiskCache::list(bool named) const {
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
    if (!named) {
      result.push_back(std::move(entry));
      continue;
    }
    // the header alone is enough to name the node
    std::ifstream in(item.path(), std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    if (head.size() > sizeof kMagic + 8) {
      std::uint64_t headerSize;
      std::memcpy(&headerSize, head.data() + sizeof kMagic, sizeof headerSize);
      if (headerSize + sizeof kMagic + 8 <= head.size()) {
        auto parsed = nlohmann::json::parse(head.substr(sizeof kMagic + 8, headerSize), nullptr, false);
        if (parsed.is_object()) {
          entry.nodeType = parsed.value("node_type", "");
          entry.nodeId = parsed.value("node_id", "");
        }
      }
    }
    result.push_back(std::move(entry));
  }
  std::sort(result.begin(), result.end(), [](const Entry& a, const Entry& b) {
    return a.lastUsed != b.lastUsed ? a.lastUsed > b.lastUsed : a.key < b.key;
  });
  return result;
}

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

static void removeNamespace(const fs::path& folder, DiskCache::GcResult& result) {
  std::error_code error;
  for (const auto& item : fs::recursive_directory_iterator(folder, error))
    if (item.is_regular_file(error) && item.path().extension() == ".entry") ++result.removedEntries;
  result.freedBytes += folderBytes(folder);
  fs::remove_all(folder, error);
}

DiskCache::Stats DiskCache::stats() const {
  Stats stats;
  for (const auto& entry : entries()) {
    ++stats.entries;
    stats.bytes += entry.bytes;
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
          now - item.last_write_time(error) > std::chrono::hours(1)) {
        result.freedBytes += item.file_size(error);
        fs::remove(item.path(), error);
      }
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
  auto kept = list(false);  // most recent first
  std::uintmax_t total = 0;
  for (const auto& entry : kept) total += entry.bytes;
  for (auto entry = kept.rbegin(); entry != kept.rend(); ++entry) {
    const bool tooOld = maxAge && now - entry->lastUsed > *maxAge;
    const bool overBudget = maxBytes && total > *maxBytes;
    if (!tooOld && !overBudget) continue;
    if (fs::remove(entry->path, error)) {
      ++result.removedEntries;
      result.freedBytes += entry->bytes;
      total -= entry->bytes;
    }
  }
}

DiskCache::GcResult DiskCache::clear() const {
  GcResult result;
  for (const auto& folder : namespaces(root_)) removeNamespace(folder, result);
  return result;
}

}  // namespace pcflow
