// Typed node parameters: kinds, defaults, ranges, docs. The schema is the one
// source of truth for validation, `pcflow describe`, the generated node
// reference, error messages and cache keys.
#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace pcflow {

enum class ParamKind { integer, real, boolean, choice, text, inputPath, outputPath, length, reals, integers, texts };

// How a length is given: an absolute value, a multiple of the cloud's mean
// spacing ("2 spacing"), a fraction of its bounding-box diagonal
// ("0.01 diagonal"), or `auto` (the node's own rule).
// `pixels` is only ever a bare unit (Render's splat size: "2" = 2 pixels,
// "1 spacing" = a world radius).
enum class LengthUnit { absolute, spacing, diagonal, automatic, pixels };

struct Length {
  double value = 0;
  LengthUnit unit = LengthUnit::absolute;

  std::string text() const;  // canonical: "0.02", "2 spacing", "0.01 diagonal", "auto"
  bool operator==(const Length&) const = default;
};

using ParamValue = std::variant<std::int64_t, double, bool, std::string, Length, std::vector<double>,
                                std::vector<std::int64_t>, std::vector<std::string>>;
using ParamValues = std::map<std::string, ParamValue, std::less<>>;

// A value as written in a pipeline or on the command line, before typing:
// one scalar, or a list of scalars.
struct ParamText {
  bool isList = false;
  std::string scalar;
  std::vector<std::string> items;
};

// A parameter value that does not fit the schema: `message` says what is
// wrong, `hint` what would be right.
class ParamError : public std::runtime_error {
 public:
  ParamError(const std::string& message, std::string hint = {})
      : std::runtime_error(message), hint_(std::move(hint)) {}
  const std::string& hint() const { return hint_; }

 private:
  std::string hint_;
};

class Param {
 public:
  static Param integer(std::string name);
  static Param real(std::string name);
  static Param boolean(std::string name);
  static Param choice(std::string name, std::vector<std::string> choices);
  static Param text(std::string name);
  // A file the node reads: cache keys hash its content, not its name.
  static Param inputPath(std::string name);
  // A file the node writes.
  static Param outputPath(std::string name);
  // `bareUnit` is what a plain number means ("0.01" = 0.01 diagonal for
  // AddNoise's sigma, an absolute length elsewhere).
  static Param length(std::string name, LengthUnit bareUnit = LengthUnit::absolute);
  static Param reals(std::string name);
  static Param integers(std::string name);
  static Param texts(std::string name);

  Param& def(std::int64_t value);
  Param& def(int value) { return def(static_cast<std::int64_t>(value)); }
  Param& def(double value);
  Param& def(bool value);
  // Parsed as if written in YAML ("2 spacing", "constant") once the
  // parameter is complete, so it may come before allowAuto() or min().
  Param& def(const char* text);
  Param& def(std::vector<double> values);
  Param& def(std::vector<std::int64_t> values);
  Param& def(std::vector<std::string> values);
  Param& min(double value);        // inclusive lower bound (numbers, lengths, list items)
  Param& max(double value);        // inclusive upper bound
  Param& above(double value);      // exclusive lower bound
  Param& size(std::size_t count);  // lists: exactly this many items
  Param& allowAuto(std::string meaning);
  // Lists of reals: names that stand for a whole list (`view: iso` for
  // [45, 35.26]); an empty list may stand for "automatic" (`range: auto`).
  Param& preset(std::string name, std::vector<double> values);
  Param& optional();               // may stay unset: no default, not required
  Param& doc(std::string text);
  // inputPath: the other files a node reads along with this one, found from
  // its path (ReadPoints: the scans a .conf lists). Cache keys hash them too,
  // so editing one reruns the node.
  using AlsoReads = std::function<std::vector<std::string>(const std::string& path)>;
  Param& alsoReads(AlsoReads files);

  const std::string& name() const { return name_; }
  ParamKind kind() const { return kind_; }
  const std::optional<ParamValue>& defaultValue() const { return default_; }
  bool required() const { return !default_ && !optional_; }
  const std::vector<std::string>& choices() const { return choices_; }
  const std::string& docText() const { return doc_; }
  bool autoAllowed() const { return !autoMeaning_.empty(); }
  const std::string& autoMeaning() const { return autoMeaning_; }
  const std::vector<std::pair<std::string, std::vector<double>>>& presets() const { return presets_; }
  LengthUnit bareUnit() const { return bareUnit_; }
  // The files alsoReads() names for `path`; none when it was not given.
  std::vector<std::string> filesAlsoRead(const std::string& path) const {
    return alsoReads_ ? alsoReads_(path) : std::vector<std::string>{};
  }

  // "integer", "real in [0, 1]", "length (0.02 | N spacing | N diagonal | auto)" ...
  std::string typeDescription() const;
  // Parses a def(text) default; NodeSpec::param() calls it. Throws
  // std::logic_error when the default does not fit the parameter.
  void finalize();
  // Types and range-checks a written value; throws ParamError.
  ParamValue parse(const ParamText& text) const;
  // The canonical JSON form used in cache keys and `pcflow fmt`.
  nlohmann::json toJson(const ParamValue& value) const;
  // The value as a person writes it back in YAML.
  std::string toText(const ParamValue& value) const;

 private:
  Param(std::string name, ParamKind kind) : name_(std::move(name)), kind_(kind) {}
  void checkRange(double value) const;
  double parseNumber(const std::string& text, bool integer) const;

  std::string name_;
  ParamKind kind_;
  std::optional<ParamValue> default_;
  std::optional<std::string> defaultText_;
  std::vector<std::string> choices_;
  std::optional<double> min_, max_, above_;
  std::optional<std::size_t> size_;
  std::string autoMeaning_;
  std::vector<std::pair<std::string, std::vector<double>>> presets_;
  LengthUnit bareUnit_ = LengthUnit::absolute;
  bool optional_ = false;
  std::string doc_;
  AlsoReads alsoReads_;
};

// The closest candidate to `word` by edit distance, for "did you mean"
// hints; empty when nothing is close.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

// `did you mean "radius"?`, or a list of what is valid when nothing is close.
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates,
                       const std::string& what);

}  // namespace pcflow
