// The error every reader and writer throws: it names the file and, where
// known, the line, so messages read "bunny.ply:14: unknown property type 'flt'".
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>

namespace pcflow {

class FormatError : public std::runtime_error {
 public:
  FormatError(const std::string& file, const std::string& message, std::size_t line = 0)
      : std::runtime_error(compose(file, message, line)), file_(file), line_(line) {}
  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }  // 1-based; 0 when not tied to a line

 private:
  static std::string compose(const std::string& file, const std::string& message, std::size_t line) {
    std::string text = file;
    if (line) text.append(":").append(std::to_string(line));
    return text.append(": ").append(message);
  }
  std::string file_;
  std::size_t line_;
};

}  // namespace pcflow
