// What a caller can tell any point-file reader (readPoints, readPly, readXyz, ...).
#pragma once
#include <string>
#include <vector>

namespace pcflow {

struct ReadOptions {
  // Text point files only (.xyz .txt .pts): the name of each value on a row,
  // e.g. {"x", "y", "z", "intensity"}; x, y and z must be present, and nx ny nz
  // become the column "normal". Empty: inferred from the first row (3 values:
  // x y z; 6: x y z nx ny nz). readPoints rejects it for other formats, whose
  // headers name their fields.
  // (`= {}` lets callers write {.dropInvalid = true} without a g++ 12
  // -Wmissing-field-initializers warning.)
  std::vector<std::string> columns = {};
  // Points with a NaN or infinite coordinate are an error naming the first
  // one; with dropInvalid they are removed (from positions and every column)
  // and the table gets a warning saying how many.
  bool dropInvalid = false;
};

}  // namespace pcflow
