// Progress events of a run, for a terminal line, JSON lines or a host
// application's own UI. Called from worker threads: implementations must be
// thread-safe.
#pragma once
#include <string>

#include "pcflow/runtime/run_record.hpp"

namespace pcflow {

class ProgressListener {
 public:
  virtual ~ProgressListener() = default;
  virtual void runStarted(std::size_t nodeCount) { (void)nodeCount; }
  virtual void nodeStarted(const std::string& id, const std::string& type) { (void)id, (void)type; }
  // fraction in [0, 1]; etaSeconds < 0 when unknown. Throttled by the runtime.
  virtual void nodeProgress(const std::string& id, double fraction, double etaSeconds) {
    (void)id, (void)fraction, (void)etaSeconds;
  }
  virtual void nodeFinished(const NodeRecord& record) { (void)record; }
  virtual void warning(const std::string& id, const std::string& message) { (void)id, (void)message; }
  virtual void runFinished(bool ok) { (void)ok; }
};

}  // namespace pcflow
