#include "pcflow/runtime/progress_printers.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace pcflow {

std::string formatSeconds(double seconds) {
  char text[32];
  if (seconds < 60)
    std::snprintf(text, sizeof text, "%.2f s", seconds);
  else
    std::snprintf(text, sizeof text, "%.1f min", seconds / 60);
  return text;
}

std::string formatBytes(std::uintmax_t bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB"};
  double value = static_cast<double>(bytes);
  std::size_t unit = 0;
  while (value >= 1000 && unit < 4) {
    value /= 1000;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, unit ? "%.1f %s" : "%.0f %s", value, units[unit]);
  return text;
}

void TerminalProgress::runStarted(std::size_t nodeCount) {
  std::lock_guard lock(mutex_);
  total_ = nodeCount;
  finished_ = 0;
}

void TerminalProgress::nodeStarted(const std::string& id, const std::string&) {
  std::lock_guard lock(mutex_);
  running_[id] = {};
  redraw();
}

void TerminalProgress::nodeProgress(const std::string& id, double fraction, double etaSeconds) {
  std::lock_guard lock(mutex_);
  running_[id] = {fraction, etaSeconds};
  redraw();
}

void TerminalProgress::clearLine() {
  if (live_) out_ << "\r\033[K";
}

void TerminalProgress::redraw() {
  if (!live_ || running_.empty()) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - lastDraw_ < std::chrono::milliseconds(100)) return;
  lastDraw_ = now;
  std::string line = "[" + std::to_string(finished_) + "/" + std::to_string(total_) + "]";
  for (const auto& [id, state] : running_) {
    char text[96];
    if (state.eta >= 0)
      std::snprintf(text, sizeof text, " %s %3.0f%% ETA %s", id.c_str(), 100 * state.fraction,
                    formatSeconds(state.eta).c_str());
    else
      std::snprintf(text, sizeof text, " %s %3.0f%%", id.c_str(), 100 * state.fraction);
    line += text;
  }
  clearLine();
  out_ << line << std::flush;
}

void TerminalProgress::nodeFinished(const NodeRecord& record) {
  std::lock_guard lock(mutex_);
  running_.erase(record.id);
  ++finished_;
  clearLine();
  char text[256];
  std::snprintf(text, sizeof text, "[%zu/%zu] %-14s %-14s %-17s %9s", finished_, total_, record.id.c_str(),
                record.type.c_str(), outcomeName(record.outcome), formatSeconds(record.seconds).c_str());
  out_ << text << '\n';
  // the lengths a node resolved (`2 spacing` -> 0.0013) and its other facts:
  // what a user checks first when a default does not suit a scan
  if (!record.notes.empty()) out_ << "        " << joinNotes(record) << '\n';
  if (!record.error.empty()) out_ << "        error: " << record.error << '\n';
  out_ << std::flush;
  lastDraw_ = {};
  redraw();
}

void TerminalProgress::warning(const std::string& id, const std::string& message) {
  std::lock_guard lock(mutex_);
  clearLine();
  out_ << "warning: " << id << ": " << message << '\n' << std::flush;
  lastDraw_ = {};
  redraw();
}

void TerminalProgress::runFinished(bool) {
  std::lock_guard lock(mutex_);
  clearLine();
  out_ << std::flush;
}

void JsonProgress::emit(const std::string& line) {
  std::lock_guard lock(mutex_);
  out_ << line << '\n' << std::flush;
}

void JsonProgress::runStarted(std::size_t nodeCount) {
  emit(nlohmann::json{{"event", "run_started"}, {"nodes", nodeCount}}.dump());
}

void JsonProgress::nodeStarted(const std::string& id, const std::string& type) {
  emit(nlohmann::json{{"event", "node_started"}, {"node", id}, {"type", type}}.dump());
}

void JsonProgress::nodeProgress(const std::string& id, double fraction, double etaSeconds) {
  nlohmann::json event{{"event", "node_progress"}, {"node", id}, {"fraction", std::round(fraction * 1000) / 1000}};
  if (etaSeconds >= 0) event["eta_seconds"] = std::round(etaSeconds * 100) / 100;
  emit(event.dump());
}

void JsonProgress::nodeFinished(const NodeRecord& record) {
  nlohmann::json event{{"event", "node_finished"},
                       {"node", record.id},
                       {"type", record.type},
                       {"outcome", outcomeName(record.outcome)},
                       {"seconds", record.seconds},
                       {"bytes", record.bytes},
                       {"key", record.key.hex()}};
  for (const auto& [key, value] : record.notes) event["notes"][key] = value;
  if (!record.error.empty()) event["error"] = record.error;
  emit(event.dump());
}

void JsonProgress::warning(const std::string& id, const std::string& message) {
  emit(nlohmann::json{{"event", "warning"}, {"node", id}, {"message", message}}.dump());
}

void JsonProgress::runFinished(bool ok) { emit(nlohmann::json{{"event", "run_finished"}, {"ok", ok}}.dump()); }

}  // namespace pcflow
