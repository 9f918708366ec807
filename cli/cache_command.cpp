// pcflow cache ls | stats | gc | clear: manage the on-disk store.
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/runtime/disk_cache.hpp"
#include "pcflow/runtime/progress_printers.hpp"
#include "pcflow/runtime/run_history.hpp"

namespace pcflow::cli {

static std::string age(std::filesystem::file_time_type when) {
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(std::filesystem::file_time_type::clock::now() - when).count();
  if (seconds < 0) return "in the future (a clock was off)";
  if (seconds < 120) return std::to_string(seconds) + " s ago";
  if (seconds < 7200) return std::to_string(seconds / 60) + " min ago";
  if (seconds < 172800) return std::to_string(seconds / 3600) + " h ago";
  return std::to_string(seconds / 86400) + " days ago";
}

// What gc or clear removed, and what it could not (then the exit status is 1).
static int report(const DiskCache::GcResult& result, std::size_t runs) {
  std::cout << "removed " << result.removedEntries << " entries and " << result.removedBlobs << " blobs, freed "
            << formatBytes(result.freedBytes) << "; " << runs << " run records\n";
  for (const auto& failure : result.failures) std::cerr << "cannot remove " << failure << '\n';
  return int(result.failures.empty() ? kOk : kRuntimeError);
}

Command addCacheCommand(CLI::App& app) {
  struct Args {
    std::string cacheDir;
    std::string maxSize;
    std::string maxAge;
  };
  auto args = std::make_shared<Args>();
  CLI::App* command = app.add_subcommand("cache", "Inspect and manage the on-disk cache");
  command->require_subcommand(1);
  command->add_option("--cache-dir", args->cacheDir, "cache folder (default: $XDG_CACHE_HOME/pcflow)");
  CLI::App* ls = command->add_subcommand("ls", "List the entries, most recently used first");
  CLI::App* stats = command->add_subcommand("stats", "Entry and blob counts and sizes");
  CLI::App* gc = command->add_subcommand("gc", "Remove stale, old or least recently used entries and run records");
  gc->add_option("--max-size", args->maxSize, "keep at most this much, e.g. 5G (0: remove every entry)");
  gc->add_option("--max-age", args->maxAge, "remove entries unused for longer, e.g. 30d");
  CLI::App* clear = command->add_subcommand("clear", "Remove every entry and run record");
  // `pcflow cache ls --cache-dir D` as well as `pcflow cache --cache-dir D ls`
  for (CLI::App* sub : {ls, stats, gc, clear}) sub->fallthrough();
  return [=] {
    const std::filesystem::path root = args->cacheDir.empty() ? defaultCacheDir() : std::filesystem::path(args->cacheDir);
    const DiskCache cache(root);
    if (ls->parsed()) {
      // an entry's bytes count the blobs it refers to, shared or not
      Table table({"key", "node", "type", "bytes", "last used"});
      for (const auto& entry : cache.entries()) {
        std::uintmax_t bytes = entry.bytes;
        for (const BlobRef& ref : entry.blobs) bytes += ref.size;
        table.addRow({entry.key.substr(0, 12), entry.nodeId, entry.nodeType, formatBytes(bytes), age(entry.lastUsed)});
      }
      std::cout << cache.namespaceDir().string() << ":\n\n" << formatTable(table, TableFormat::markdown);
    } else if (stats->parsed()) {
      const auto s = cache.stats();
      std::cout << "cache: " << cache.namespaceDir().string() << "\nentries: " << s.entries << "\nblobs: " << s.blobs
                << "\nsize: " << formatBytes(s.entryBytes + s.blobBytes) << " (entries " << formatBytes(s.entryBytes)
                << ", blobs " << formatBytes(s.blobBytes) << ")\nthe entries refer to: " << formatBytes(s.referencedBlobBytes)
                << " of blobs (a shared blob counted each time)""\nstale builds: " << s.staleNamespaces << " (" << formatBytes(s.staleBytes) << ", removed by `pcflow cache gc`)\n";
    } else if (gc->parsed()) {
      std::optional<std::uintmax_t> maxBytes;
      std::optional<std::chrono::seconds> maxAge;
      try {
        if (gc->count("--max-size")) maxBytes = parseBytes(args->maxSize);
        if (gc->count("--max-age")) maxAge = parseDuration(args->maxAge);
      } catch (const std::invalid_argument& e) {
        std::cerr << "cache gc: " << e.what() << '\n';
        return int(kInvalid);
      }
      return report(cache.gc(maxBytes, maxAge), pruneRunHistory(root, maxAge));
    } else if (clear->parsed()) {
      return report(cache.clear(), clearRunHistory(root));
    }
    return int(kOk);
  };
}

}  // namespace pcflow::cli
