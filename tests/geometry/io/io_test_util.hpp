// Helpers shared by the tests of geometry/io: catching the FormatError a
// call must throw (scratch folders and file writes: support/files.hpp).
#pragma once
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>

#include "pcflow/geometry/io/format_error.hpp"
#include "pcflow/geometry/io/read_options.hpp"
#include "support/files.hpp"

namespace pcflow::test {

// Writes `text` to dir/name and reads it back with `read` (readPly, readOff...).
template <class Reader>
auto readWritten(const TempDir& dir, const std::string& name, const std::string& text, Reader read,
                 const ReadOptions& options = {}) {
  writeFile(dir / name, text);
  return read(dir / name, options);
}

// The FormatError `call` throws; the test fails when it throws nothing.
template <class Call>
FormatError formatErrorOf(Call&& call) {
  try {
    call();
  } catch (const FormatError& error) {
    return error;
  }
  FAIL("expected a FormatError, nothing was thrown");
  throw std::logic_error("unreachable");
}

}  // namespace pcflow::test
