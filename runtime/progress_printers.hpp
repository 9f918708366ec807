// Ready-made progress listeners: a terminal printer (a live line with
// percent and ETA on a TTY, one line per finished node elsewhere) and JSON
// lines for host applications.
#pragma once
#include <chrono>
#include <map>
#include <mutex>
#include <ostream>
#include <string>

#include "pcflow/runtime/progress.hpp"

namespace pcflow {

class TerminalProgress final : public ProgressListener {
 public:
  // live: redraw a status line in place (a TTY); otherwise print only
  // finished nodes, one line each.
  TerminalProgress(std::ostream& out, bool live) : out_(out), live_(live) {}
  void runStarted(std::size_t nodeCount) override;
  void nodeStarted(const std::string& id, const std::string& type) override;
  void nodeProgress(const std::string& id, double fraction, double etaSeconds) override;
  void nodeFinished(const NodeRecord& record) override;
  void warning(const std::string& id, const std::string& message) override;
  void runFinished(bool ok) override;

 private:
  void redraw();  // holds mutex_
  void clearLine();
  struct Running {
    double fraction = 0;
    double eta = -1;
  };
  std::ostream& out_;
  bool live_;
  std::mutex mutex_;
  std::size_t total_ = 0, finished_ = 0;
  std::map<std::string, Running> running_;
  std::chrono::steady_clock::time_point lastDraw_{};
};

class JsonProgress final : public ProgressListener {
 public:
  explicit JsonProgress(std::ostream& out) : out_(out) {}
  void runStarted(std::size_t nodeCount) override;
  void nodeStarted(const std::string& id, const std::string& type) override;
  void nodeProgress(const std::string& id, double fraction, double etaSeconds) override;
  void nodeFinished(const NodeRecord& record) override;
  void warning(const std::string& id, const std::string& message) override;
  void runFinished(bool ok) override;

 private:
  void emit(const std::string& line);
  std::ostream& out_;
  std::mutex mutex_;
};

// "0.12 s", "1.5 min"
std::string formatSeconds(double seconds);
// "12.3 MB"
std::string formatBytes(std::uintmax_t bytes);

}  // namespace pcflow
