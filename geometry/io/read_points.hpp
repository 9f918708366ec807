// Reading any supported point file, and the building blocks every reader in
// this folder shares (file access, the finite-coordinate check, the mapping
// of a file's fields onto columns, a line scanner for text formats).
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "pcflow/geometry/io/point_table.hpp"
#include "pcflow/geometry/io/read_options.hpp"

namespace pcflow {

// Reads a point file with the reader its extension names (case-insensitive):
// .ply; .xyz .txt .pts (text rows); .pcd; .off; .obj (vertices only); .conf
// (a Scanalyze alignment: its scans as one cloud, readConfPoints in
// scan_conf.hpp; `options` applies to each scan).
// Throws FormatError for another extension, for a file that cannot be read
// ("cannot open 'x.ply': No such file or directory"), for malformed content,
// and for non-finite coordinates unless options.dropInvalid. An empty cloud is
// returned as such: whether that is an error is the caller's decision.
PointTable readPoints(const std::filesystem::path& file, const ReadOptions& options = {});

// The column names readPoints would produce for `file`, from its header only
// (PLY/PCD header; XYZ: options.columns or the first data row; OFF: the
// header keyword; OBJ: the first lines, so a `normal` it promises may still be
// dropped, with a warning, when the file's vn count differs from its v count;
// .conf: the columns its scans share, then `scan`).
// For checking a pipeline before anything runs.
std::vector<std::string> probeColumns(const std::filesystem::path& file,
                                      const ReadOptions& options = {});

// The other files readPoints(file) reads: the scans a .conf lists, missing
// ones too (one that appears changes what is read); none for other formats,
// nor for a .conf that cannot be read (readPoints says why). What a cache
// key must hash besides `file`.
std::vector<std::filesystem::path> filesAlsoRead(const std::filesystem::path& file);

// ---- Building blocks of the readers ---------------------------------------

// The whole file. FormatError "cannot open 'FILE': <strerror>" when it is
// missing, a folder or unreadable.
std::string readFileBytes(const std::filesystem::path& file);

// The file's first whole lines, about `maxBytes` of them, for header probes;
// `complete` says whether that is the whole file.
struct FileHead {
  std::string text;
  bool complete = true;
};
FileHead readFileHead(const std::filesystem::path& file, std::size_t maxBytes = std::size_t{1} << 20);

// The check every reader applies to its result before returning it: a point
// with a NaN or infinite coordinate is a FormatError naming the first such
// point (0-based) unless options.dropInvalid, which removes those points from
// positions and every column and adds a warning with their number.
void checkFiniteCoordinates(PointTable& table, const std::filesystem::path& file,
                            const ReadOptions& options);

// One field of a file's records, as its header declares it.
struct FieldSpec {
  std::string name;
  int count = 1;         // values per record (PCD COUNT); a column of that width
  ColumnType type = ColumnType::f64;  // the column type that holds its values losslessly
  bool skip = false;     // padding or list data: read past, not kept
};

// Where each value of a record goes. Fields are flattened: a field of count c
// contributes c consecutive values.
struct ColumnLayout {
  static constexpr int kPositions = -1;
  static constexpr int kSkipped = -2;
  struct Target {
    int column = kSkipped;  // index into `columns`, or kPositions, or kSkipped
    int component = 0;      // 0..width-1 (0..2 for positions)
  };
  std::vector<ColumnData> columns;  // name, width and type; values empty
  std::vector<Target> targets;      // one per flattened value of a record
  std::vector<std::string> names() const;
};

// The naming rules of pcflow's point files, shared by every reader:
//   x y z -> positions (when withPositions; then all three are required),
//   nx ny nz -> "normal", red green blue -> "color",
//   NAME_x NAME_y NAME_z -> NAME (width 3), NAME_0 .. NAME_k -> NAME (width k+1),
//   anything else -> its own name, width = count.
// A grouped column takes the common type of its fields. Columns keep the order of
// their first field. Errors (missing x/y/z, duplicate names) are FormatErrors
// at `file`:`line`.
ColumnLayout layoutColumns(const std::vector<FieldSpec>& fields, bool withPositions,
                           const std::string& file, std::size_t line);

class TextScanner;

// Fills a PointTable value by value through a ColumnLayout.
class TableBuilder {
 public:
  // `capacity`: the number of points to allocate for; set() grows the table
  // past it when needed, so it is a hint (readers bound it by the file size
  // so that a header claiming 10^12 points cannot exhaust memory).
  TableBuilder(ColumnLayout layout, std::size_t capacity);
  void set(std::size_t point, std::size_t value, double x) {
    if (point >= capacity_) grow(point + 1);
    const ColumnLayout::Target& target = targets_[value];
    if (target.column == ColumnLayout::kPositions) {
      table_.positions[point][target.component] = x;
    } else if (target.column >= 0) {
      ColumnData& column = table_.columns[static_cast<std::size_t>(target.column)];
      column.values.set(point * static_cast<std::size_t>(column.width) + static_cast<std::size_t>(target.component), x);
    }
  }
  // set() for a number read from text: a text file can write 300, -1, 2.5
  // or nan for a uchar property, which its u8 column cannot hold (and
  // converting would be undefined behaviour), so an integer column's value
  // must fit it exactly; a FormatError at the scanner's line otherwise.
  // Binary values always fit: their type chose the column's.
  void setFromText(std::size_t point, std::size_t value, double x, const TextScanner& scanner);
  std::size_t valueCount() const { return targets_.size(); }
  // The table of the first `pointCount` points.
  PointTable take(std::size_t pointCount);

 private:
  void grow(std::size_t minimum);
  std::vector<ColumnLayout::Target> targets_;
  PointTable table_;
  std::size_t capacity_ = 0;
};

// Binary scalar types of PLY and PCD records.
enum class ScalarType { int8, uint8, int16, uint16, int32, uint32, int64, uint64, float32, float64 };
std::size_t scalarSize(ScalarType type);
bool isIntegerType(ScalarType type);
// The column type that holds every value of a file's scalar type exactly:
// uint8 -> u8; int8, int16, uint16, int32 -> i32; float32 -> f32; the others
// (uint32, 64-bit integers, float64) -> f64.
ColumnType columnTypeFor(ScalarType type);
// The value at `bytes` (scalarSize(type) of them, any alignment), byte order
// reversed first when `swapBytes`.
double loadScalar(ScalarType type, const char* bytes, bool swapBytes);

// `token` as a number by std::from_chars (also "+1", "inf", "nan"); false when
// it is not one whole number.
bool parseNumber(std::string_view token, double& value);

// Walks a text buffer line by line (LF, CRLF, or CR alone: old Mac files)
// and splits lines into tokens.
class TextScanner {
 public:
  // Scans text[offset..]; the first line there is number linesBefore + 1.
  TextScanner(std::string_view text, std::string file, std::size_t offset = 0,
              std::size_t linesBefore = 0);

  // Moves to the next line; false at the end of the text. The line excludes
  // its LF (or CRLF, or lone CR) and trailing blanks.
  bool nextLine();
  // Moves to the next line that has data once everything from `comment` on is
  // cut ('\0': no comments); blank lines are skipped.
  bool nextDataLine(char comment = '\0');

  std::string_view line() const { return line_; }
  std::size_t lineNumber() const { return lineNumber_; }  // 1-based, current line
  std::size_t offset() const { return next_; }            // byte just past the current line
  const std::string& file() const { return file_; }

  // Commas separate tokens too (CSV-like XYZ files).
  void setCommaSeparates(bool commaSeparates) { commaSeparates_ = commaSeparates; }
  // The next token of the current line; false when none is left.
  bool token(std::string_view& out);
  // The next token as a number; false when none is left. Throws a FormatError
  // at this line when the token is not a number.
  bool number(double& value);
  // The next token as a count (a non-negative integer); throws when missing.
  std::size_t count(const char* what);
  bool atLineEnd();

  [[noreturn]] void fail(const std::string& message) const;

 private:
  bool isSeparator(char c) const {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' ||
           (commaSeparates_ && c == ',');
  }
  std::string_view text_;
  std::string file_;
  std::size_t next_;
  std::size_t lineNumber_;
  std::string_view line_;
  std::size_t cursor_ = 0;  // within line_
  bool commaSeparates_ = false;
  bool noLineFeedLeft_ = false;  // searched to the end once: no LF after next_
};

}  // namespace pcflow
