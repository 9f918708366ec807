#include "pcflow/runtime/snapshot_fingerprint.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <regex>
#include <sstream>
#include <unordered_map>

#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/graph/compare_util.hpp"
#include "pcflow/graph/frames.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/runtime/base64.hpp"

namespace pcflow {
namespace {

constexpr int kFingerprintVersion = 1;

// splitmix64's finaliser: a cheap, well-mixed hash of one 64-bit word.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// A double's bits, with every NaN one NaN and -0 as +0: values the compares
// treat as equal hash alike.
std::uint64_t canonicalBits(double value) {
  if (std::isnan(value)) value = std::numeric_limits<double>::quiet_NaN();
  if (value == 0) value = 0;
  return std::bit_cast<std::uint64_t>(value);
}

std::string hex64(std::uint64_t value) {
  std::ostringstream text;
  text << std::hex;
  text.width(16);
  text.fill('0');
  text << value;
  return text.str();
}

// How a channel's rows are compared by the type's compare: positions within
// `position` x the bounding-box diagonal, numbers by relative tolerance (or
// by angle when 3 wide and unit vectors on both sides), integers exactly.
enum class Kind { positions, numbers, integers };

const char* kindName(Kind kind) {
  switch (kind) {
    case Kind::positions: return "positions";
    case Kind::numbers: return "numbers";
    case Kind::integers: return "integers";
  }
  return "";
}

// One per-row quantity of a value, as the fingerprint sees it.
struct Channel {
  std::string name;  // as the messages name it: "positions", "column 'normal'"
  Kind kind = Kind::numbers;
  int width = 1;
  std::size_t rows = 0;
  bool keyedByOrigin = false;
  std::function<double(std::size_t, int)> at;
  double scale = 0;  // positions: the bounding-box diagonal their tolerance is relative to
  bool unitVectors = false;             // numbers, 3 wide, every row a unit (or zero) vector
  std::optional<std::size_t> nonUnitRow;  // numbers, 3 wide: a row that is not one

  Vec3 vec3(std::size_t row) const { return {at(row, 0), at(row, 1), at(row, 2)}; }
};

// A value as channels of rows, and each row's key: its origin when the type
// compares points matched by origin, else its index.
struct Channels {
  std::vector<Channel> list;
  std::vector<std::uint64_t> originKeys;  // empty: rows are keyed by index

  std::uint64_t key(const Channel& channel, std::size_t row) const {
    return channel.keyedByOrigin ? originKeys[row] : row;
  }
};

Channel makeChannel(std::string name, Kind kind, int width, std::size_t rows, bool keyedByOrigin,
                    std::function<double(std::size_t, int)> at, double scale = 0) {
  Channel channel;
  channel.name = std::move(name);
  channel.kind = kind;
  channel.width = width;
  channel.rows = rows;
  channel.keyedByOrigin = keyedByOrigin;
  channel.at = std::move(at);
  channel.scale = scale;
  return channel;
}

void classifyVectors(Channel& channel) {
  if (channel.kind != Kind::numbers || channel.width != 3) return;
  for (std::size_t row = 0; row < channel.rows && !channel.nonUnitRow; ++row)
    if (!isUnitOrZero(channel.vec3(row))) channel.nonUnitRow = row;
  channel.unitVectors = !channel.nonUnitRow;
}

Channel vectorChannel(std::string name, Kind kind, const std::vector<Vec3>& field) {
  return makeChannel(std::move(name), kind, 3, field.size(), false,
                     [&field](std::size_t row, int c) { return field[row][c]; },
                     kind == Kind::positions ? boundingBoxDiagonal(field) : 0);
}

// The cloud's positions and columns; keyed by origin when matchPoints would
// pair points by it (a 1-wide origin column of distinct values).
Channels channelsOf(const PointCloud& cloud) {
  Channels channels;
  const Column* origin = cloud.find("origin");
  if (origin && origin->width() == 1) {
    channels.originKeys.resize(cloud.size());
    for (std::size_t row = 0; row < cloud.size(); ++row) channels.originKeys[row] = canonicalBits(origin->at(row));
    std::vector<std::uint64_t> sorted = channels.originKeys;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) channels.originKeys.clear();
  }
  const bool byOrigin = !channels.originKeys.empty();
  const Positions positions = cloud.positions();
  channels.list.push_back(makeChannel("positions", Kind::positions, 3, cloud.size(), byOrigin,
                           [positions](std::size_t row, int c) { return positions[row][c]; },
                           boundingBoxDiagonal(positions)));
  for (const Column& column : cloud.columns())
    channels.list.push_back(makeChannel("column '" + column.name() + "'", column.integer() ? Kind::integers : Kind::numbers,
                             column.width(), column.rows(), byOrigin,
                             [&column](std::size_t row, int c) { return column.at(row, c); }));
  for (auto& channel : channels.list) classifyVectors(channel);
  return channels;
}

Channels channelsOf(const Frames& frames) {
  Channels channels;
  channels.list.push_back(vectorChannel("centroid", Kind::positions, frames.centroid));
  channels.list.push_back(vectorChannel("normal", Kind::numbers, frames.normal));
  channels.list.push_back(vectorChannel("tangent", Kind::numbers, frames.tangent));
  channels.list.push_back(vectorChannel("bitangent", Kind::numbers, frames.bitangent));
  channels.list.push_back(vectorChannel("eigenvalues", Kind::numbers, frames.eigenvalues));
  channels.list.push_back(makeChannel("frame status", Kind::integers, 1, frames.status.size(), false,
                           [&frames](std::size_t row, int) { return static_cast<double>(frames.status[row]); }));
  for (auto& channel : channels.list) classifyVectors(channel);
  return channels;
}

// Neighbor lists compare offsets and indices exactly.
Channels channelsOf(const Neighbors& neighbors) {
  Channels channels;
  channels.list.push_back(makeChannel("neighbor offsets", Kind::integers, 1, neighbors.offsets.size(), false,
                           [&neighbors](std::size_t row, int) { return static_cast<double>(neighbors.offsets[row]); }));
  channels.list.push_back(makeChannel("neighbor indices", Kind::integers, 1, neighbors.indices.size(), false,
                           [&neighbors](std::size_t row, int) { return static_cast<double>(neighbors.indices[row]); }));
  return channels;
}

// ---- Exact, order-free hashes ----------------------------------------------

std::uint64_t termHash(std::uint64_t key, int component, std::uint64_t bits) {
  return mix(mix(mix(key) ^ static_cast<std::uint64_t>(component)) ^ bits);
}

// The sum (mod 2^64) of one hash per (row key, component, value): it does not
// depend on the rows' order, and any one changed value changes it. Over all
// values, or only the non-finite ones (which the block sums leave out).
std::uint64_t exactHash(const Channels& channels, const Channel& channel, bool nonFiniteOnly) {
  std::uint64_t sum = 0;
  for (std::size_t row = 0; row < channel.rows; ++row)
    for (int c = 0; c < channel.width; ++c) {
      const double value = channel.at(row, c);
      if (!nonFiniteOnly || !std::isfinite(value)) sum += termHash(channels.key(channel, row), c, canonicalBits(value));
    }
  return sum;
}

// ---- Block sums --------------------------------------------------------------

// A row's block and weight follow from its key alone, so they are the same
// in the recorded value and the checked one. Weights lie in [1, 2) and differ
// from row to row, so values swapped between two rows of one block change its
// weighted sum.
std::size_t blockOf(std::uint64_t key, std::size_t blocks) { return mix(key) % blocks; }
double weightOf(std::uint64_t key) {
  return 1.0 + static_cast<double>(mix(key ^ 0xa0761d6478bd642full) >> 11) * 0x1p-53;
}

// What is summed: a row's components, or for unit vectors compared up to
// sign the products x_i x_j (i <= j), which a sign flip leaves unchanged.
enum class Terms { components, products };

int termWidth(const Channel& channel, Terms terms) { return terms == Terms::components ? channel.width : 6; }

// Per block and term: the sum of w x over finite x, and of w |x|; per block
// the sum of the weights, of w e and of w e^2 (e: a unit vector's length
// error ||v| - 1|), and the row count.
struct BlockSums {
  std::vector<double> sums, magnitudes;  // [block * width + term]
  std::vector<double> weights, lengthErrors, squaredLengthErrors;
  std::vector<std::size_t> rows;
};

BlockSums blockSums(const Channels& channels, const Channel& channel, Terms terms, std::size_t blocks) {
  const int width = termWidth(channel, terms);
  const std::size_t cells = blocks * static_cast<std::size_t>(width);
  BlockSums result{std::vector<double>(cells), std::vector<double>(cells), std::vector<double>(blocks),
                   std::vector<double>(blocks), std::vector<double>(blocks), std::vector<std::size_t>(blocks)};
  double x[6];
  for (std::size_t row = 0; row < channel.rows; ++row) {
    const std::uint64_t key = channels.key(channel, row);
    const std::size_t block = blockOf(key, blocks);
    const double w = weightOf(key);
    if (terms == Terms::products) {
      const Vec3 v = channel.vec3(row);
      const double products[6] = {v.x() * v.x(), v.y() * v.y(), v.z() * v.z(),
                                  v.x() * v.y(), v.x() * v.z(), v.y() * v.z()};
      std::copy(std::begin(products), std::end(products), x);
    } else {
      for (int c = 0; c < width; ++c) x[c] = channel.at(row, c);
    }
    for (int c = 0; c < width; ++c) {
      if (!std::isfinite(x[c])) continue;
      const std::size_t cell = block * static_cast<std::size_t>(width) + static_cast<std::size_t>(c);
      result.sums[cell] += w * x[c];
      result.magnitudes[cell] += w * std::abs(x[c]);
    }
    result.weights[block] += w;
    ++result.rows[block];
    if (channel.unitVectors) {
      const double e = std::abs(channel.vec3(row).norm() - 1);
      result.lengthErrors[block] += w * e;
      result.squaredLengthErrors[block] += w * e * e;
    }
  }
  return result;
}

template <class T>
std::string encode(const std::vector<T>& values) {
  ByteWriter out;
  out.array(std::span<const T>(values));
  return base64Encode(out.bytes());
}

template <class T>
std::vector<T> decode(const nlohmann::json& text, std::optional<std::size_t> size, const std::string& what) {
  const std::string bytes = base64Decode(text.get<std::string>());
  ByteReader in(bytes);
  std::vector<T> values = in.array<T>();
  in.expectEnd();
  if (size && values.size() != *size) throw CorruptData(what + " has " + std::to_string(values.size()) +
                                                        " entries, not " + std::to_string(*size));
  return values;
}

bool keepsProducts(const Channel& channel, bool signFree) { return channel.unitVectors && signFree; }

std::size_t blockCount(const Channels& channels, bool signFree, std::size_t bytes) {
  std::size_t terms = 0, rows = 1;
  for (const auto& channel : channels.list) {
    if (channel.kind == Kind::integers) continue;
    terms += static_cast<std::size_t>(channel.width) + (keepsProducts(channel, signFree) ? 6 : 0);
    rows = std::max(rows, channel.rows);
  }
  if (terms == 0) return 1;
  return std::clamp<std::size_t>(bytes / (2 * sizeof(double) * terms), 1, rows);
}

nlohmann::json channelJson(const Channels& channels, const Channel& channel, std::size_t blocks, bool signFree) {
  nlohmann::json json = {{"name", channel.name}, {"kind", kindName(channel.kind)}, {"width", channel.width}};
  if (channel.kind == Kind::integers) {
    json["hash"] = hex64(exactHash(channels, channel, false));
    return json;
  }
  if (channel.kind == Kind::positions) json["scale"] = channel.scale;
  if (channel.width == 3 && channel.kind == Kind::numbers) json["unit_vectors"] = channel.unitVectors;
  json["non_finite"] = hex64(exactHash(channels, channel, true));
  const BlockSums components = blockSums(channels, channel, Terms::components, blocks);
  json["sums"] = encode(components.sums);
  json["magnitudes"] = encode(components.magnitudes);
  if (channel.unitVectors) {
    json["length_errors"] = encode(components.lengthErrors);
    json["squared_length_errors"] = encode(components.squaredLengthErrors);
  }
  if (keepsProducts(channel, signFree)) {
    const BlockSums products = blockSums(channels, channel, Terms::products, blocks);
    json["product_sums"] = encode(products.sums);
    json["product_magnitudes"] = encode(products.magnitudes);
  }
  return json;
}

// A bound on |sum of w (a - b)| over a block when every row is within
// tolerance, from the per-row bound of the type's compare (docs/design-notes.md,
// "Snapshot fingerprints"), plus a margin for the rounding of the sums.
struct BlockCheck {
  const Channel& channel;
  const CompareTolerance& tolerance;
  bool byAngle;   // unit vectors on both sides: compared by angle
  Terms terms;

  double allowed(const BlockSums& expected, const BlockSums& actual, std::size_t block, std::size_t cell) const {
    const double magnitudes = expected.magnitudes[cell] + actual.magnitudes[cell];
    const double rounding = static_cast<double>(actual.rows[block] + 4) * 0x1p-52 * magnitudes;
    const double weights = actual.weights[block];
    if (channel.kind == Kind::positions)
      return tolerance.position * std::max(channel.scale, std::numeric_limits<double>::min()) * weights + rounding;
    if (!byAngle) return tolerance.relative * magnitudes + tolerance.absolute * weights + rounding;
    // |u - v| <= e_u + e_v + chord for vectors of length 1 +- e whose
    // directions are `chord` apart; their products x_i x_j differ by at most
    // e_u (2 + e_u) + e_v (2 + e_v) + 2 chord + chord^2.
    const double angle = std::min(tolerance.angleDegrees, 180.0) * std::numbers::pi / 180;
    const double chord = 2 * std::sin(angle / 2);
    const double e = expected.lengthErrors[block] + actual.lengthErrors[block];
    if (terms == Terms::components) return e + chord * weights + rounding;
    const double e2 = expected.squaredLengthErrors[block] + actual.squaredLengthErrors[block];
    return 2 * e + e2 + (2 * chord + chord * chord) * weights + rounding;
  }
};

void checkChannel(const nlohmann::json& stored, const Channels& channels, const Channel& channel, std::size_t blocks,
                  const CompareTolerance& tolerance, std::vector<std::string>& differences) {
  if (channel.kind == Kind::integers) {
    if (stored.at("hash").get<std::string>() != hex64(exactHash(channels, channel, false)))
      differences.push_back(channel.name + ": its exact values differ (an order-free hash of them changed)");
    return;
  }
  if (stored.at("non_finite").get<std::string>() != hex64(exactHash(channels, channel, true)))
    differences.push_back(channel.name + ": its non-finite values (NaN, infinities) differ");
  Channel recorded = channel;
  if (channel.kind == Kind::positions) recorded.scale = stored.at("scale").get<double>();
  const bool byAngle = stored.value("unit_vectors", false) && channel.unitVectors;
  const Terms terms = byAngle && tolerance.signFreeVectors ? Terms::products : Terms::components;
  const int width = termWidth(channel, terms);
  const std::size_t cells = blocks * static_cast<std::size_t>(width);
  BlockSums expected;
  const bool products = terms == Terms::products;
  expected.sums = decode<double>(stored.at(products ? "product_sums" : "sums"), cells, channel.name + " sums");
  expected.magnitudes =
      decode<double>(stored.at(products ? "product_magnitudes" : "magnitudes"), cells, channel.name + " magnitudes");
  if (byAngle) {
    expected.lengthErrors = decode<double>(stored.at("length_errors"), blocks, channel.name + " length errors");
    expected.squaredLengthErrors =
        decode<double>(stored.at("squared_length_errors"), blocks, channel.name + " length errors");
  }
  const BlockSums actual = blockSums(channels, channel, terms, blocks);
  const BlockCheck check{recorded, tolerance, byAngle, terms};
  std::size_t failed = 0;
  double worst = 0;
  for (std::size_t block = 0; block < blocks; ++block) {
    bool blockFailed = false;
    for (int c = 0; c < width; ++c) {
      const std::size_t cell = block * static_cast<std::size_t>(width) + static_cast<std::size_t>(c);
      const double difference = std::abs(expected.sums[cell] - actual.sums[cell]);
      const double allowed = check.allowed(expected, actual, block, cell);
      if (difference <= allowed) continue;
      blockFailed = true;
      worst = std::max(worst, allowed > 0 ? difference / allowed : std::numeric_limits<double>::infinity());
    }
    failed += blockFailed ? 1 : 0;
  }
  if (failed) {
    std::ostringstream line;
    line << channel.name << ": the weighted sums of " << failed << " of " << blocks
         << " blocks of rows differ beyond what the tolerance allows (worst: " << worst
         << " x the bound); the blocks cover every row, sampled or not";
    differences.push_back(line.str());
  }
}

// ---- The sample ---------------------------------------------------------------

PointCloud gather(const PointCloud& cloud, const std::vector<std::size_t>& rows) {
  auto positions = std::make_shared<std::vector<Vec3>>();
  positions->reserve(rows.size());
  for (std::size_t row : rows) positions->push_back(cloud.positions()[row]);
  std::vector<Column> columns;
  for (const Column& column : cloud.columns()) {
    // in the column's own type, so the sample compares like the cloud
    const auto width = static_cast<std::size_t>(column.width());
    ColumnValues values(column.type(), rows.size() * width);
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (std::size_t c = 0; c < width; ++c) values.set(r * width + c, column.at(rows[r], static_cast<int>(c)));
    columns.push_back(Column::fromValues(column.name(), column.width(), std::move(values)));
  }
  return PointCloud(std::move(positions), std::move(columns));
}

Frames gather(const Frames& frames, const std::vector<std::size_t>& rows) {
  Frames sample;
  for (std::size_t row : rows) {
    sample.centroid.push_back(frames.centroid[row]);
    sample.normal.push_back(frames.normal[row]);
    sample.tangent.push_back(frames.tangent[row]);
    sample.bitangent.push_back(frames.bitangent[row]);
    sample.eigenvalues.push_back(frames.eigenvalues[row]);
    sample.status.push_back(frames.status[row]);
  }
  return sample;
}

std::size_t rowCount(const PointCloud& cloud) { return cloud.size(); }
std::size_t rowCount(const Frames& frames) { return frames.size(); }

// Every (rows / count)-th row, and the rows that make the sample compare as
// the whole value would: the bounding-box extremes of the positions (the
// tolerance of positions scales with the diagonal) and, for a 3-wide column
// that is not of unit vectors, one row showing it (or the sample would be
// compared by angle).
std::vector<std::size_t> sampleRows(const Channels& channels, std::size_t rows, std::size_t count) {
  std::vector<std::size_t> picked;
  for (std::size_t j = 0; j < count; ++j) picked.push_back(j * rows / count);
  for (const auto& channel : channels.list) {
    if (channel.rows != rows || rows == 0) continue;
    if (channel.kind == Kind::positions) {
      for (int c = 0; c < 3; ++c) {
        std::size_t low = 0, high = 0;
        for (std::size_t row = 1; row < rows; ++row) {
          if (channel.at(row, c) < channel.at(low, c)) low = row;
          if (channel.at(row, c) > channel.at(high, c)) high = row;
        }
        picked.push_back(low);
        picked.push_back(high);
      }
    }
    if (channel.nonUnitRow) picked.push_back(*channel.nonUnitRow);
  }
  std::sort(picked.begin(), picked.end());
  picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
  return picked;
}

// The compare names rows "#i", i into the sample: name the recorded row.
std::string withRecordedRows(const std::string& line, const std::vector<std::uint64_t>& rows) {
  static const std::regex index("#([0-9]+)");
  std::string out;
  auto last = line.cbegin();
  for (std::sregex_iterator it(line.begin(), line.end(), index), end; it != end; ++it) {
    out.append(last, line.cbegin() + it->position());
    const std::size_t i = std::stoull((*it)[1].str());
    out += "#" + (i < rows.size() ? std::to_string(rows[i]) : (*it)[1].str());
    last = line.cbegin() + it->position() + it->length();
  }
  out.append(last, line.cend());
  return out;
}

template <class T>
nlohmann::json sampleJson(const T& data, const Channels& channels, std::size_t bytes, const FingerprintOptions& options) {
  const std::size_t rows = rowCount(data);
  const std::size_t rowBytes = std::max<std::size_t>(1, byteSizeOf(data) / std::max<std::size_t>(1, rows));
  const std::size_t count = std::min(rows, std::clamp(bytes / rowBytes, options.minSample, options.maxSample));
  const std::vector<std::size_t> picked = sampleRows(channels, rows, count);
  ByteWriter out;
  serializeValue(gather(data, picked), out);
  return {{"rows", encode(std::vector<std::uint64_t>(picked.begin(), picked.end()))},
          {"value", base64Encode(out.bytes())}};
}

template <class T>
void checkSample(const nlohmann::json& sample, const T& actual, const Channels& channels,
                 const CompareTolerance& tolerance, std::vector<std::string>& differences) {
  const std::vector<std::uint64_t> rows = decode<std::uint64_t>(sample.at("rows"), std::nullopt, "the sample's rows");
  const std::string bytes = base64Decode(sample.at("value").get<std::string>());
  ByteReader reader(bytes);
  const auto expected = std::static_pointer_cast<const T>(deserializeValue(TypeTag<T>{}, reader));
  reader.expectEnd();
  if (rowCount(*expected) != rows.size()) throw CorruptData("the sample's rows and values differ in number");
  std::vector<std::size_t> actualRows;
  if constexpr (std::is_same_v<T, PointCloud>) {
    if (!channels.originKeys.empty()) {
      std::unordered_map<std::uint64_t, std::size_t> byOrigin;
      for (std::size_t row = 0; row < channels.originKeys.size(); ++row) byOrigin.emplace(channels.originKeys[row], row);
      const Column& origin = expected->column("origin");
      for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto found = byOrigin.find(canonicalBits(origin.at(i)));
        if (found == byOrigin.end()) {
          differences.push_back("the sampled point of origin " + std::to_string(origin.at(i)) + " is missing");
          return;
        }
        actualRows.push_back(found->second);
      }
    }
  }
  if (actualRows.empty())
    for (std::uint64_t row : rows) {
      if (row >= rowCount(actual)) throw CorruptData("a sampled row is out of range");
      actualRows.push_back(row);
    }
  const CompareReport report = compareValues(*expected, gather(actual, actualRows), tolerance);
  for (const auto& line : report.differences)
    differences.push_back("sampled rows (" + std::to_string(rows.size()) + " of " + std::to_string(rowCount(actual)) +
                          "): " + withRecordedRows(line, rows));
}

std::vector<std::string> channelNames(const nlohmann::json& stored) {
  std::vector<std::string> names;
  for (const auto& channel : stored)
    names.push_back(channel.at("name").get<std::string>() + " (" + channel.at("kind").get<std::string>() + " x" +
                    std::to_string(channel.at("width").get<int>()) + ")");
  return names;
}

std::vector<std::string> channelNames(const Channels& channels) {
  std::vector<std::string> names;
  for (const auto& channel : channels.list)
    names.push_back(channel.name + " (" + kindName(channel.kind) + " x" + std::to_string(channel.width) + ")");
  return names;
}

// Types whose rows can be gathered into a smaller value of the same type.
template <class T>
constexpr bool kSampled = requires(const T& data) { gather(data, std::vector<std::size_t>{}); };

template <class T>
nlohmann::json fingerprintOf(const T& data, const CompareTolerance& tolerance, const FingerprintOptions& options) {
  const Channels channels = channelsOf(data);
  const std::size_t sumBytes = kSampled<T> ? options.budget / 2 : options.budget;
  const std::size_t blocks = blockCount(channels, tolerance.signFreeVectors, sumBytes);
  nlohmann::json fingerprint = {{"version", kFingerprintVersion},
                                {"keys", channels.originKeys.empty() ? "index" : "origin"},
                                {"sign_free_vectors", tolerance.signFreeVectors},
                                {"blocks", blocks}};
  nlohmann::json list = nlohmann::json::array();
  for (const auto& channel : channels.list)
    list.push_back(channelJson(channels, channel, blocks, tolerance.signFreeVectors));
  fingerprint["channels"] = std::move(list);
  if constexpr (kSampled<T>) fingerprint["sample"] = sampleJson(data, channels, options.budget / 2, options);
  return fingerprint;
}

template <class T>
std::vector<std::string> checkFingerprint(const nlohmann::json& fingerprint, const T& actual,
                                          const CompareTolerance& tolerance) {
  std::vector<std::string> differences;
  const bool recordedSignFree = fingerprint.at("sign_free_vectors").get<bool>();
  if (recordedSignFree != tolerance.signFreeVectors) {
    // unit vectors up to sign are summed as products, which must have been kept
    differences.push_back(std::string("the fingerprint was made with sign_free_vectors: ") +
                          (recordedSignFree ? "true" : "false") + ", the snapshot's tolerance says " +
                          (tolerance.signFreeVectors ? "true" : "false") + ": record the snapshot again");
    return differences;
  }
  const Channels channels = channelsOf(actual);
  const std::string keys = channels.originKeys.empty() ? "index" : "origin";
  if (fingerprint.at("keys").get<std::string>() != keys) {
    differences.push_back("rows were matched by " + fingerprint.at("keys").get<std::string>() +
                          " when recorded, by " + keys + " now (an origin column of distinct values is needed)");
    return differences;
  }
  if constexpr (kSampled<T>) checkSample(fingerprint.at("sample"), actual, channels, tolerance, differences);
  const nlohmann::json& stored = fingerprint.at("channels");
  if (channelNames(stored) != channelNames(channels)) {
    differences.push_back("channels: expected [" + joinNames(channelNames(stored)) + "], got [" +
                          joinNames(channelNames(channels)) + "]");
    return differences;
  }
  const std::size_t blocks = fingerprint.at("blocks").get<std::size_t>();
  if (blocks == 0) throw CorruptData("no blocks");
  for (std::size_t i = 0; i < channels.list.size(); ++i)
    checkChannel(stored[i], channels, channels.list[i], blocks, tolerance, differences);
  return differences;
}

}  // namespace

std::optional<nlohmann::json> makeFingerprint(const Value& value, const CompareTolerance& tolerance,
                                              const FingerprintOptions& options) {
  if (value.is<PointCloud>()) return fingerprintOf(value.as<PointCloud>(), tolerance, options);
  if (value.is<Frames>()) return fingerprintOf(value.as<Frames>(), tolerance, options);
  if (value.is<Neighbors>()) return fingerprintOf(value.as<Neighbors>(), tolerance, options);
  return std::nullopt;
}

std::vector<std::string> compareWithFingerprint(const nlohmann::json& fingerprint, const Value& value,
                                                const CompareTolerance& tolerance) {
  const int version = fingerprint.value("version", 0);
  if (version != kFingerprintVersion)
    return {"the snapshot's fingerprint has version " + std::to_string(version) + "; this pcflow reads version " +
            std::to_string(kFingerprintVersion) + ": record the snapshot again"};
  try {
    if (value.is<PointCloud>()) return checkFingerprint(fingerprint, value.as<PointCloud>(), tolerance);
    if (value.is<Frames>()) return checkFingerprint(fingerprint, value.as<Frames>(), tolerance);
    if (value.is<Neighbors>()) return checkFingerprint(fingerprint, value.as<Neighbors>(), tolerance);
  } catch (const std::exception& e) {
    return {std::string("the snapshot's fingerprint is unreadable: ") + e.what()};
  }
  return {"a " + std::string(value.typeName()) + " has no fingerprint"};
}

}  // namespace pcflow
