// Errors in a pipeline, each tied to a file, line and column, all reported
// at once.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace pcflow {

struct SourceLocation {
  std::string file;  // a path, "<string>", or "--set k=v" for command-line overrides
  int line = 0;      // 1-based; 0 when the error concerns the whole file
  int column = 0;    // 1-based

  std::string text() const;  // "demo.yaml:12:5"
};

struct Diagnostic {
  SourceLocation where;
  std::string message;
  std::string hint;  // e.g. `did you mean "radius"?`

  std::string text() const;  // "demo.yaml:12:5: error: unknown parameter 'radus' (hint: did you mean "radius"?)"
};

// Text from a file or the command line, made safe to echo in a message:
// bytes that are not printable (controls such as ESC, DEL) or not UTF-8
// become \xNN, so that a file cannot rewrite the terminal, and text longer
// than `limit` bytes is cut there, with its length: "qqq... (30002 bytes)".
std::string echoable(const std::string& text, std::size_t limit = 60);

class PipelineError : public std::runtime_error {
 public:
  explicit PipelineError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace pcflow
