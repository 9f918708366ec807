#include "pcflow/geometry/io/read_points.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cerrno>
#include <climits>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <optional>

#include "pcflow/geometry/io/format_error.hpp"
#include "pcflow/geometry/io/off.hpp"
#include "pcflow/geometry/io/pcd.hpp"
#include "pcflow/geometry/io/ply.hpp"
#include "pcflow/geometry/io/scan_conf.hpp"
#include "pcflow/geometry/io/xyz.hpp"

namespace pcflow {

namespace {

enum class FileKind { ply, text, pcd, off, obj, conf };

constexpr const char* kSupportedExtensions = ".ply .xyz .txt .pts .pcd .off .obj .conf";

FileKind kindOf(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".ply") return FileKind::ply;
  if (extension == ".xyz" || extension == ".txt" || extension == ".pts") return FileKind::text;
  if (extension == ".pcd") return FileKind::pcd;
  if (extension == ".off") return FileKind::off;
  if (extension == ".obj") return FileKind::obj;
  if (extension == ".conf") return FileKind::conf;
  throw FormatError(file.string(),
                    (extension.empty() ? std::string("no file extension")
                                       : "unknown point file extension '" + extension + "'") +
                        " (supported: " + kSupportedExtensions + ")");
}

// `columns` names the values of text rows; other formats name their fields
// in their headers, so a `columns` option there is a mistake worth reporting.
// (A .conf passes it on to its scans, where readPoints checks it again.)
void rejectColumnsOption(const std::filesystem::path& file, const ReadOptions& options) {
  if (!options.columns.empty())
    throw FormatError(file.string(),
                      "the 'columns' option applies only to text point files "
                      "(.xyz .txt .pts); this format names its fields in its header");
}

std::string openError(const std::filesystem::path& file, int error) {
  return "cannot open '" + file.string() + "': " +
         (error ? std::strerror(error) : "read failed");
}

std::ifstream openForReading(const std::filesystem::path& file) {
  std::error_code ignored;
  if (std::filesystem::is_directory(file, ignored))
    throw FormatError(file.string(), openError(file, EISDIR));
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FormatError(file.string(), openError(file, errno));
  return in;
}

}  // namespace

PointTable readPoints(const std::filesystem::path& file, const ReadOptions& options) {
  const FileKind kind = kindOf(file);
  if (kind != FileKind::text && kind != FileKind::conf) rejectColumnsOption(file, options);
  // Each reader ends with checkFiniteCoordinates, so every result here has
  // been through the same validation.
  switch (kind) {
    case FileKind::ply: return readPly(file, options);
    case FileKind::text: return readXyz(file, options);
    case FileKind::pcd: return readPcd(file, options);
    case FileKind::off: return readOff(file, options);
    case FileKind::obj: return readObjVertices(file, options);
    case FileKind::conf: return readConfPoints(file, options);
  }
  throw FormatError(file.string(), "unhandled file kind");
}

std::vector<std::string> probeColumns(const std::filesystem::path& file,
                                      const ReadOptions& options) {
  const FileKind kind = kindOf(file);
  if (kind != FileKind::text && kind != FileKind::conf) rejectColumnsOption(file, options);
  switch (kind) {
    case FileKind::ply: return probePlyColumns(file);
    case FileKind::text: return probeXyzColumns(file, options);
    case FileKind::pcd: return probePcdColumns(file);
    case FileKind::off: return probeOffColumns(file);
    case FileKind::obj: return probeObjColumns(file);
    case FileKind::conf: return probeConfColumns(file, options);
  }
  throw FormatError(file.string(), "unhandled file kind");
}

std::vector<std::filesystem::path> filesAlsoRead(const std::filesystem::path& file) {
  std::vector<std::filesystem::path> files;
  try {
    if (kindOf(file) == FileKind::conf)
      for (const ScanPose& scan : readScanConf(file)) files.push_back(scan.file);
  } catch (const FormatError&) {
    // an unknown extension or a broken .conf: reading it reports that
  }
  return files;
}

std::string readFileBytes(const std::filesystem::path& file) {
  std::ifstream in = openForReading(file);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw FormatError(file.string(), openError(file, errno));
  in.seekg(0, std::ios::beg);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size))
    throw FormatError(file.string(), openError(file, errno));
  return bytes;
}

FileHead readFileHead(const std::filesystem::path& file, std::size_t maxBytes) {
  std::ifstream in = openForReading(file);
  FileHead head;
  head.text.resize(maxBytes);
  in.read(head.text.data(), static_cast<std::streamsize>(maxBytes));
  head.text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw FormatError(file.string(), openError(file, errno));
  if (head.text.size() < maxBytes) return head;
  head.complete = in.peek() == std::char_traits<char>::eof();
  if (!head.complete) {
    // Whole lines only, so a probe never sees a row cut in half.
    const std::size_t lastNewline = head.text.rfind('\n');
    head.text.resize(lastNewline == std::string::npos ? 0 : lastNewline + 1);
  }
  return head;
}

// Faces whose corners are not all points of the file are dropped, with a
// warning: a point reader should not fail on faces it does not need.
static void dropBrokenFaces(PointTable& table) {
  const std::size_t pointCount = table.positions.size();
  PointTable kept;
  std::vector<Index> corners;
  std::size_t broken = 0;
  for (std::size_t f = 0; f < table.faceCount(); ++f) {
    corners.assign(table.faceIndices.begin() + static_cast<std::ptrdiff_t>(table.faceOffsets[f]),
                   table.faceIndices.begin() + static_cast<std::ptrdiff_t>(table.faceOffsets[f + 1]));
    if (corners.size() < 3 || std::any_of(corners.begin(), corners.end(), [&](Index c) { return c >= pointCount; }))
      ++broken;
    else
      kept.addFace(corners);
  }
  if (!broken) return;
  table.faceOffsets = std::move(kept.faceOffsets);
  table.faceIndices = std::move(kept.faceIndices);
  table.warnings.push_back("dropped " + std::to_string(broken) + " face" + (broken == 1 ? "" : "s") +
                           " with fewer than 3 corners or corners that are not vertices of the file");
}

void checkFiniteCoordinates(PointTable& table, const std::filesystem::path& file,
                            const ReadOptions& options) {
  dropBrokenFaces(table);
  const std::size_t pointCount = table.positions.size();
  std::size_t invalidCount = 0;
  std::size_t firstInvalid = 0;
  for (std::size_t i = 0; i < pointCount; ++i) {
    if (table.positions[i].allFinite()) continue;
    if (invalidCount++ == 0) firstInvalid = i;
  }
  if (invalidCount == 0) return;
  if (!options.dropInvalid) {
    const Vec3& p = table.positions[firstInvalid];
    throw FormatError(
        file.string(),
        std::to_string(invalidCount) + " point" + (invalidCount == 1 ? " has" : "s have") +
            " non-finite coordinates, the first is point " + std::to_string(firstInvalid) +
            " (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
            std::to_string(p.z()) + "); set drop_invalid: true to drop such points");
  }
  std::vector<bool> keep(pointCount);
  for (std::size_t i = 0; i < pointCount; ++i) keep[i] = table.positions[i].allFinite();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < pointCount; ++i)
    if (keep[i]) table.positions[kept++] = table.positions[i];
  table.positions.resize(kept);
  for (ColumnData& column : table.columns) {
    const auto width = static_cast<std::size_t>(column.width);
    std::size_t out = 0;
    for (std::size_t i = 0; i < pointCount; ++i) {
      if (!keep[i]) continue;
      for (std::size_t c = 0; c < width; ++c) column.values.move(i * width + c, out * width + c);
      ++out;
    }
    column.values.resize(kept * width);
  }
  if (table.faceCount() > 0) {
    // renumber the corners; a face touching a dropped point goes with it
    std::vector<std::size_t> newIndex(pointCount);
    for (std::size_t i = 0, next = 0; i < pointCount; ++i) newIndex[i] = keep[i] ? next++ : pointCount;
    PointTable faces;
    std::vector<Index> corners;
    for (std::size_t f = 0; f < table.faceCount(); ++f) {
      corners.clear();
      for (std::size_t c = table.faceOffsets[f]; c < table.faceOffsets[f + 1]; ++c) {
        const Index corner = table.faceIndices[c];
        if (newIndex[corner] == pointCount) break;
        corners.push_back(static_cast<Index>(newIndex[corner]));
      }
      if (corners.size() == table.faceOffsets[f + 1] - table.faceOffsets[f]) faces.addFace(corners);
    }
    table.faceOffsets = std::move(faces.faceOffsets);
    table.faceIndices = std::move(faces.faceIndices);
  }
  table.warnings.push_back("dropped " + std::to_string(invalidCount) + " point" +
                           (invalidCount == 1 ? "" : "s") + " with non-finite coordinates");
}

std::vector<std::string> ColumnLayout::names() const {
  std::vector<std::string> result;
  result.reserve(columns.size());
  for (const ColumnData& column : columns) result.push_back(column.name);
  return result;
}

ColumnLayout layoutColumns(const std::vector<FieldSpec>& fields, bool withPositions,
                           const std::string& file, std::size_t line) {
  const std::size_t fieldCount = fields.size();
  // Field index by name, for the kept single-valued fields that may group.
  std::map<std::string, std::size_t, std::less<>> single;
  {
    std::map<std::string, std::size_t, std::less<>> seen;
    for (std::size_t f = 0; f < fieldCount; ++f) {
      if (fields[f].skip) continue;
      if (fields[f].count < 1)
        throw FormatError(file, "field '" + fields[f].name + "' has count " +
                                    std::to_string(fields[f].count), line);
      if (!seen.emplace(fields[f].name, f).second)
        throw FormatError(file, "field '" + fields[f].name + "' is declared twice", line);
      if (fields[f].count == 1) single.emplace(fields[f].name, f);
    }
  }

  // member[f]: the group (output column) field f belongs to, and its component.
  constexpr std::size_t kUngrouped = SIZE_MAX;
  constexpr std::size_t kPosition = SIZE_MAX - 1;
  struct Member {
    std::size_t group = kUngrouped;
    int component = 0;
  };
  std::vector<Member> member(fieldCount);
  struct Group {
    std::string name;
    std::vector<std::size_t> fields;  // by component
  };
  std::vector<Group> groups;
  auto unclaimed = [&](std::string_view name) -> std::optional<std::size_t> {
    const auto it = single.find(name);
    if (it == single.end() || member[it->second].group != kUngrouped) return std::nullopt;
    return it->second;
  };
  auto claim = [&](std::string name, const std::vector<std::size_t>& members) {
    for (std::size_t c = 0; c < members.size(); ++c)
      member[members[c]] = {groups.size(), static_cast<int>(c)};
    groups.push_back({std::move(name), members});
  };
  auto claimTriplet = [&](const std::string& name, std::string_view a, std::string_view b,
                          std::string_view c) {
    const auto fa = unclaimed(a), fb = unclaimed(b), fc = unclaimed(c);
    if (fa && fb && fc) claim(name, {*fa, *fb, *fc});
  };

  if (withPositions) {
    constexpr std::array<const char*, 3> axes{"x", "y", "z"};
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const auto f = unclaimed(axes[axis]);
      if (!f) {
        std::string found;
        for (const FieldSpec& field : fields)
          if (!field.skip) found += (found.empty() ? "" : " ") + field.name;
        throw FormatError(file, std::string("no '") + axes[axis] +
                                    "' field: points need x, y and z (found: " +
                                    (found.empty() ? "none" : found) + ")", line);
      }
      member[*f] = {kPosition, static_cast<int>(axis)};
    }
  }
  claimTriplet("normal", "nx", "ny", "nz");
  claimTriplet("color", "red", "green", "blue");
  for (std::size_t f = 0; f < fieldCount; ++f) {
    const std::string& name = fields[f].name;
    if (fields[f].skip || fields[f].count != 1 || member[f].group != kUngrouped) continue;
    if (name.size() > 2 && name.ends_with("_x")) {
      const std::string base = name.substr(0, name.size() - 2);
      claimTriplet(base, base + "_x", base + "_y", base + "_z");
    } else if (name.size() > 2 && name.ends_with("_0")) {
      const std::string base = name.substr(0, name.size() - 2);
      std::vector<std::size_t> run{f};
      while (const auto next = unclaimed(base + "_" + std::to_string(run.size())))
        run.push_back(*next);
      if (run.size() >= 2) claim(base, run);
    }
  }

  ColumnLayout layout;
  std::vector<std::size_t> columnOfGroup(groups.size(), kUngrouped);
  std::vector<std::size_t> columnOfField(fieldCount, kUngrouped);
  for (std::size_t f = 0; f < fieldCount; ++f) {
    if (fields[f].skip || member[f].group == kPosition) continue;
    if (member[f].group == kUngrouped) {
      columnOfField[f] = layout.columns.size();
      layout.columns.push_back({fields[f].name, fields[f].count, ColumnValues(fields[f].type)});
    } else if (columnOfGroup[member[f].group] == kUngrouped) {
      const Group& group = groups[member[f].group];
      ColumnType type = fields[group.fields.front()].type;
      for (const std::size_t g : group.fields) type = commonColumnType(type, fields[g].type);
      columnOfGroup[member[f].group] = layout.columns.size();
      layout.columns.push_back({group.name, static_cast<int>(group.fields.size()), ColumnValues(type)});
    }
  }
  {  // a set, not a pairwise search: 80,000 PLY properties made that quadratic
    std::set<std::string_view> names;
    for (const auto& column : layout.columns)
      if (!names.insert(column.name).second)
        throw FormatError(file, "two sets of fields make the column '" + column.name + "'", line);
  }

  for (std::size_t f = 0; f < fieldCount; ++f) {
    ColumnLayout::Target target;
    if (fields[f].skip) {
      target.column = ColumnLayout::kSkipped;
    } else if (member[f].group == kPosition) {
      target = {ColumnLayout::kPositions, member[f].component};
    } else if (member[f].group == kUngrouped) {
      target.column = static_cast<int>(columnOfField[f]);
    } else {
      target = {static_cast<int>(columnOfGroup[member[f].group]), member[f].component};
    }
    // A field of count c fills components 0..c-1 of its own column; grouped
    // and position fields have count 1.
    for (int c = 0; c < std::max(fields[f].count, 1); ++c)
      layout.targets.push_back({target.column, target.component + c});
  }
  return layout;
}

TableBuilder::TableBuilder(ColumnLayout layout, std::size_t capacity)
    : targets_(std::move(layout.targets)) {
  table_.columns = std::move(layout.columns);
  grow(capacity);
}

void TableBuilder::grow(std::size_t minimum) {
  capacity_ = std::max(minimum, 2 * capacity_);
  table_.positions.resize(capacity_, Vec3::Zero());
  for (ColumnData& column : table_.columns)
    column.values.resize(capacity_ * static_cast<std::size_t>(column.width));
}

void TableBuilder::setFromText(std::size_t point, std::size_t value, double x, const TextScanner& scanner) {
  const ColumnLayout::Target& target = targets_[value];
  if (target.column >= 0) {
    const ColumnData& column = table_.columns[static_cast<std::size_t>(target.column)];
    const ColumnType type = column.values.type();
    if (isIntegerColumn(type) && !fitsColumnType(x, type)) {
      std::array<char, 32> digits;
      const auto written = std::to_chars(digits.data(), digits.data() + digits.size(), x);
      scanner.fail("value " + std::string(digits.data(), written.ptr) + " does not fit its declared type: column '" +
                   column.name + "' is " + std::string(columnTypeName(type)) +
                   (type == ColumnType::u8 ? " (integers 0 to 255)" : " (32-bit integers)"));
    }
  }
  set(point, value, x);
}

PointTable TableBuilder::take(std::size_t pointCount) {
  table_.positions.resize(pointCount, Vec3::Zero());
  table_.positions.shrink_to_fit();
  for (ColumnData& column : table_.columns) {
    column.values.resize(pointCount * static_cast<std::size_t>(column.width));
    column.values.shrinkToFit();
  }
  return std::move(table_);
}

std::size_t scalarSize(ScalarType type) {
  switch (type) {
    case ScalarType::int8:
    case ScalarType::uint8: return 1;
    case ScalarType::int16:
    case ScalarType::uint16: return 2;
    case ScalarType::int32:
    case ScalarType::uint32:
    case ScalarType::float32: return 4;
    case ScalarType::int64:
    case ScalarType::uint64:
    case ScalarType::float64: return 8;
  }
  return 0;
}

bool isIntegerType(ScalarType type) {
  return type != ScalarType::float32 && type != ScalarType::float64;
}

ColumnType columnTypeFor(ScalarType type) {
  switch (type) {
    case ScalarType::uint8: return ColumnType::u8;
    case ScalarType::int8:
    case ScalarType::int16:
    case ScalarType::uint16:
    case ScalarType::int32: return ColumnType::i32;
    case ScalarType::float32: return ColumnType::f32;
    case ScalarType::uint32:
    case ScalarType::int64:
    case ScalarType::uint64:
    case ScalarType::float64: break;
  }
  return ColumnType::f64;
}

namespace {

template <class T>
T loadAs(const char* bytes, bool swapBytes) {
  T value;
  if (swapBytes) {
    std::array<char, sizeof(T)> reversed;
    std::reverse_copy(bytes, bytes + sizeof(T), reversed.begin());
    std::memcpy(&value, reversed.data(), sizeof(T));
  } else {
    std::memcpy(&value, bytes, sizeof(T));
  }
  return value;
}

}  // namespace

double loadScalar(ScalarType type, const char* bytes, bool swapBytes) {
  switch (type) {
    case ScalarType::int8: return loadAs<std::int8_t>(bytes, false);
    case ScalarType::uint8: return loadAs<std::uint8_t>(bytes, false);
    case ScalarType::int16: return loadAs<std::int16_t>(bytes, swapBytes);
    case ScalarType::uint16: return loadAs<std::uint16_t>(bytes, swapBytes);
    case ScalarType::int32: return loadAs<std::int32_t>(bytes, swapBytes);
    case ScalarType::uint32: return loadAs<std::uint32_t>(bytes, swapBytes);
    // 64-bit integers above 2^53 lose their low bits as doubles; point
    // attributes that large (ids, timestamps) are rare in point files.
    case ScalarType::int64: return static_cast<double>(loadAs<std::int64_t>(bytes, swapBytes));
    case ScalarType::uint64: return static_cast<double>(loadAs<std::uint64_t>(bytes, swapBytes));
    case ScalarType::float32: return static_cast<double>(loadAs<float>(bytes, swapBytes));
    case ScalarType::float64: return loadAs<double>(bytes, swapBytes);
  }
  return 0;
}

bool parseNumber(std::string_view token, double& value) {
  const char* first = token.data();
  const char* last = token.data() + token.size();
  // from_chars takes no leading '+', which some writers emit.
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-') ++first;
  if (first == last) return false;
  const auto [end, error] = std::from_chars(first, last, value);
  return error == std::errc() && end == last;
}

TextScanner::TextScanner(std::string_view text, std::string file, std::size_t offset,
                         std::size_t linesBefore)
    : text_(text), file_(std::move(file)), next_(std::min(offset, text.size())),
      lineNumber_(linesBefore) {}

bool TextScanner::nextLine() {
  if (next_ >= text_.size()) {
    line_ = {};
    cursor_ = 0;
    return false;
  }
  const char* start = text_.data() + next_;
  const std::size_t left = text_.size() - next_;
  const void* newline = noLineFeedLeft_ ? nullptr : std::memchr(start, '\n', left);
  if (!newline) noLineFeedLeft_ = true;  // so that a CR-only file is not searched to its end at every line
  std::size_t length = newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - start) : left;
  std::size_t breakLength = newline ? 1 : 0;
  // a CR before the LF that does not end the line (or with no LF) ends it: CR-only line breaks
  if (const void* cr = std::memchr(start, '\r', length)) {
    const auto at = static_cast<std::size_t>(static_cast<const char*>(cr) - start);
    if (at + 1 < length || !newline) {
      length = at;
      breakLength = 1;
    }
  }
  next_ += length + breakLength;
  std::size_t end = length;
  while (end > 0 && (start[end - 1] == '\r' || start[end - 1] == ' ' || start[end - 1] == '\t'))
    --end;
  line_ = std::string_view(start, end);
  cursor_ = 0;
  ++lineNumber_;
  return true;
}

bool TextScanner::nextDataLine(char comment) {
  while (nextLine()) {
    if (comment != '\0') {
      const std::size_t cut = line_.find(comment);
      if (cut != std::string_view::npos) line_ = line_.substr(0, cut);
    }
    if (!atLineEnd()) return true;
  }
  return false;
}

bool TextScanner::atLineEnd() {
  while (cursor_ < line_.size() && isSeparator(line_[cursor_])) ++cursor_;
  return cursor_ == line_.size();
}

bool TextScanner::token(std::string_view& out) {
  if (atLineEnd()) return false;
  const std::size_t begin = cursor_;
  while (cursor_ < line_.size() && !isSeparator(line_[cursor_])) ++cursor_;
  out = line_.substr(begin, cursor_ - begin);
  return true;
}

bool TextScanner::number(double& value) {
  if (atLineEnd()) return false;
  // from_chars straight on the line (no separate pass to find the token's
  // end); the number must then end at a separator or the end of the line.
  const char* const begin = line_.data() + cursor_;
  const char* const last = line_.data() + line_.size();
  const char* first = begin;
  if (*first == '+' && last - first > 1 && first[1] != '-') ++first;  // from_chars takes no '+'
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc() || (end != last && !isSeparator(*end))) {
    std::string_view text;
    token(text);
    fail("'" + std::string(text) + "' is not a number");
  }
  cursor_ = static_cast<std::size_t>(end - line_.data());
  return true;
}

std::size_t TextScanner::count(const char* what) {
  std::string_view text;
  if (!token(text)) fail(std::string("missing ") + what);
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size())
    fail(std::string("bad ") + what + " '" + std::string(text) +
         "' (expected a non-negative integer)");
  return value;
}

void TextScanner::fail(const std::string& message) const {
  throw FormatError(file_, message, lineNumber_);
}

}  // namespace pcflow
