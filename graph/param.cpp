#include "pcflow/graph/param.hpp"

#include "pcflow/graph/diagnostics.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace pcflow {
namespace {

std::string formatNumber(double value) {
  if (value == std::floor(value) && std::abs(value) < 1e15) return std::to_string(static_cast<long long>(value));
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  // the shortest form that reads back identically
  for (int precision = 1; precision < 17; ++precision) {
    char shorter[32];
    std::snprintf(shorter, sizeof shorter, "%.*g", precision, value);
    if (std::strtod(shorter, nullptr) == value) return shorter;
  }
  return text;
}

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return {};
  const auto end = text.find_last_not_of(" \t");
  return text.substr(begin, end - begin + 1);
}

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

const char* unitName(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::absolute: return "absolute";
    case LengthUnit::spacing: return "spacing";
    case LengthUnit::diagonal: return "diagonal";
    case LengthUnit::automatic: return "auto";
    case LengthUnit::pixels: return "pixels";
  }
  return "";
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t bestDistance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& candidate : candidates) {
    const std::size_t distance = editDistance(word, candidate);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = candidate;
    }
  }
  return best;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates,
                       const std::string& what) {
  const std::string best = closestMatch(word, candidates);
  if (!best.empty()) return "did you mean \"" + best + "\"?";
  if (candidates.empty()) return "there are no " + what;
  std::string list;
  for (const auto& candidate : candidates) list += (list.empty() ? "" : ", ") + candidate;
  return what + ": " + list;
}

std::string Length::text() const {
  switch (unit) {
    case LengthUnit::absolute: return formatNumber(value);
    case LengthUnit::spacing: return formatNumber(value) + " spacing";
    case LengthUnit::diagonal: return formatNumber(value) + " diagonal";
    case LengthUnit::automatic: return "auto";
    case LengthUnit::pixels: return formatNumber(value) + " pixels";
  }
  return {};
}

Param Param::integer(std::string name) { return Param(std::move(name), ParamKind::integer); }
Param Param::real(std::string name) { return Param(std::move(name), ParamKind::real); }
Param Param::boolean(std::string name) { return Param(std::move(name), ParamKind::boolean); }
Param Param::choice(std::string name, std::vector<std::string> choices) {
  Param param(std::move(name), ParamKind::choice);
  param.choices_ = std::move(choices);
  return param;
}
Param Param::text(std::string name) { return Param(std::move(name), ParamKind::text); }
Param Param::inputPath(std::string name) { return Param(std::move(name), ParamKind::inputPath); }
Param Param::outputPath(std::string name) { return Param(std::move(name), ParamKind::outputPath); }
Param Param::length(std::string name, LengthUnit bareUnit) {
  Param param(std::move(name), ParamKind::length);
  param.bareUnit_ = bareUnit;
  return param;
}
Param Param::reals(std::string name) { return Param(std::move(name), ParamKind::reals); }
Param Param::integers(std::string name) { return Param(std::move(name), ParamKind::integers); }
Param Param::texts(std::string name) { return Param(std::move(name), ParamKind::texts); }

static std::logic_error schemaError(const std::string& param, const std::string& message) {
  return std::logic_error("parameter '" + param + "': " + message);
}

Param& Param::def(std::int64_t value) {
  if (kind_ == ParamKind::real) return def(static_cast<double>(value));
  if (kind_ != ParamKind::integer) throw schemaError(name_, "integer default on a non-integer");
  default_ = value;
  return *this;
}
Param& Param::def(double value) {
  if (kind_ != ParamKind::real) throw schemaError(name_, "real default on a non-real");
  default_ = value;
  return *this;
}
Param& Param::def(bool value) {
  if (kind_ != ParamKind::boolean) throw schemaError(name_, "boolean default on a non-boolean");
  default_ = value;
  return *this;
}
Param& Param::def(const char* text) {
  defaultText_ = text;
  return *this;
}

void Param::finalize() {
  if (!defaultText_) return;
  ParamText written;
  written.scalar = *defaultText_;
  try {
    default_ = parse(written);
  } catch (const ParamError& e) {
    throw schemaError(name_, std::string("bad default '") + *defaultText_ + "': " + e.what());
  }
  defaultText_.reset();
}
Param& Param::def(std::vector<double> values) {
  if (kind_ != ParamKind::reals) throw schemaError(name_, "list default on a non-list");
  default_ = std::move(values);
  return *this;
}
Param& Param::def(std::vector<std::int64_t> values) {
  if (kind_ != ParamKind::integers) throw schemaError(name_, "integer list default on a non-integer list");
  default_ = std::move(values);
  return *this;
}
Param& Param::def(std::vector<std::string> values) {
  if (kind_ != ParamKind::texts) throw schemaError(name_, "list default on a non-list");
  default_ = std::move(values);
  return *this;
}
Param& Param::min(double value) { min_ = value; return *this; }
Param& Param::max(double value) { max_ = value; return *this; }
Param& Param::above(double value) { above_ = value; return *this; }
Param& Param::size(std::size_t count) { size_ = count; return *this; }
Param& Param::preset(std::string name, std::vector<double> values) {
  if (kind_ != ParamKind::reals) throw schemaError(name_, "only lists of reals take presets");
  presets_.emplace_back(std::move(name), std::move(values));
  return *this;
}

Param& Param::allowAuto(std::string meaning) {
  if (kind_ != ParamKind::length) throw schemaError(name_, "only lengths take auto");
  autoMeaning_ = std::move(meaning);
  return *this;
}
Param& Param::optional() { optional_ = true; return *this; }
Param& Param::doc(std::string text) { doc_ = std::move(text); return *this; }
Param& Param::alsoReads(AlsoReads files) { alsoReads_ = std::move(files); return *this; }

std::string Param::typeDescription() const {
  std::string range;
  if (above_ || min_ || max_) {
    std::string low = above_ ? "(" + formatNumber(*above_) : min_ ? "[" + formatNumber(*min_) : "(-inf";
    std::string high = max_ ? formatNumber(*max_) + "]" : "inf)";
    range = " in " + low + ", " + high;
  }
  std::string items = size_ ? " of " + std::to_string(*size_) : "";
  switch (kind_) {
    case ParamKind::integer: return "integer" + range;
    case ParamKind::real: return "real" + range;
    case ParamKind::boolean: return "boolean";
    case ParamKind::choice: {
      std::string list;
      for (const auto& choice : choices_) list += (list.empty() ? "" : " | ") + choice;
      return "one of " + list;
    }
    case ParamKind::text: return "text";
    case ParamKind::inputPath: return "path (read)";
    case ParamKind::outputPath: return "path (written)";
    case ParamKind::length: {
      std::string bare = bareUnit_ == LengthUnit::diagonal ? "N (x diagonal)" : bareUnit_ == LengthUnit::pixels ? "N (pixels)" : "N";
      return "length" + range + " (" + bare + " | N spacing | N diagonal" +
             (bareUnit_ != LengthUnit::absolute ? " | N absolute" : "") +
             (autoAllowed() ? " | auto" : "") + ")";
    }
    case ParamKind::reals: {
      std::string names;
      for (const auto& preset : presets_) names += " | " + preset.first;
      return "list" + items + " of reals" + range + names;
    }
    case ParamKind::integers: return "list" + items + " of integers" + range;
    case ParamKind::texts: return "list" + items + " of texts";
  }
  return {};
}

void Param::checkRange(double value) const {
  const bool ok = (!min_ || value >= *min_) && (!max_ || value <= *max_) && (!above_ || value > *above_);
  if (!ok) {
    std::string bound = above_ ? "> " + formatNumber(*above_) : "";
    if (min_) bound += (bound.empty() ? ">= " : " and >= ") + formatNumber(*min_);
    if (max_) bound += (bound.empty() ? "<= " : " and <= ") + formatNumber(*max_);
    throw ParamError("value " + formatNumber(value) + " is out of range", "'" + name_ + "' must be " + bound);
  }
}

// A length as written, "0.5 spacing" or "0.5spacing", split into its number
// and its unit: the number is the longest prefix a number parser reads
// (after an optional '+'), so no space is needed; without one, the split is
// at the first blank as before (and the number's error names it).
static std::pair<std::string, std::string> splitLength(const std::string& text) {
  const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  double ignored = 0;
  const auto [at, error] = std::from_chars(begin, text.data() + text.size(), ignored);
  const std::size_t split = error == std::errc() ? static_cast<std::size_t>(at - text.data()) : text.find_first_of(" \t");
  if (split == std::string::npos) return {text, ""};
  return {text.substr(0, split), trim(text.substr(split))};
}

// The unit as pcflow names it, for the spellings that can mean only one:
// any case, and the plural ("2 spacings", "0.1 diagonals"); `pixels` where
// the parameter takes pixels ("1 pixel" too). Anything else is returned
// lowercased, for the caller to refuse.
static std::string lengthUnitName(const std::string& written, bool pixels) {
  const std::string unit = lowercase(written);
  for (const std::string known : {"spacing", "diagonal", "absolute"})
    if (unit == known || unit == known + "s") return known;
  if (pixels && (unit == "pixels" || unit == "pixel")) return "pixels";
  return unit;
}

double Param::parseNumber(const std::string& raw, bool integer) const {
  const std::string text = trim(raw);
  double value = 0;
  const char* end = text.data() + text.size();
  const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  auto [at, error] = std::from_chars(begin, end, value);
  if (text.empty() || error != std::errc() || at != end || !std::isfinite(value))
    throw ParamError("expected " + std::string(integer ? "an integer" : "a number") + ", got '" + echoable(raw) + "'",
                     "'" + name_ + "' is " + typeDescription());
  if (integer && (value != std::floor(value) || std::abs(value) > 9.0e15))
    throw ParamError("expected an integer, got '" + echoable(raw) + "'", "'" + name_ + "' is " + typeDescription());
  checkRange(value);
  return value;
}

ParamValue Param::parse(const ParamText& written) const {
  const bool isList = kind_ == ParamKind::reals || kind_ == ParamKind::integers || kind_ == ParamKind::texts;
  if (written.isList && !isList)
    throw ParamError("expected a single value, got a list", "'" + name_ + "' is " + typeDescription());
  if (isList && !written.isList)
    for (const auto& [name, values] : presets_)
      if (lowercase(trim(written.scalar)) == name) return values;
  if (isList) {
    // a single scalar is a list of one
    std::vector<std::string> items = written.isList ? written.items : std::vector<std::string>{written.scalar};
    if (size_ && items.size() != *size_) {
      std::string names;
      for (const auto& preset : presets_) names += (names.empty() ? "" : ", ") + preset.first;
      throw ParamError("expected " + std::to_string(*size_) + " items, got " + std::to_string(items.size()),
                       "'" + name_ + "' is " + typeDescription() + (names.empty() ? "" : ", or one of " + names));
    }
    if (kind_ == ParamKind::texts) return items;
    if (kind_ == ParamKind::reals) {
      std::vector<double> values;
      for (const auto& item : items) values.push_back(parseNumber(item, false));
      return values;
    }
    std::vector<std::int64_t> values;
    for (const auto& item : items) values.push_back(static_cast<std::int64_t>(parseNumber(item, true)));
    return values;
  }
  const std::string text = trim(written.scalar);
  switch (kind_) {
    case ParamKind::integer: return static_cast<std::int64_t>(parseNumber(text, true));
    case ParamKind::real: return parseNumber(text, false);
    case ParamKind::boolean: {
      const std::string lower = lowercase(text);
      if (lower == "true" || lower == "yes" || lower == "on") return true;
      if (lower == "false" || lower == "no" || lower == "off") return false;
      // a hint like every other kind's (diagnostics promise one per error)
      throw ParamError("expected true or false, got '" + echoable(written.scalar) + "'",
                       "'" + name_ + "' is " + typeDescription());
    }
    case ParamKind::choice: {
      if (std::find(choices_.begin(), choices_.end(), text) != choices_.end()) return text;
      throw ParamError("'" + echoable(text) + "' is not a valid " + name_, didYouMean(text, choices_, "valid values"));
    }
    case ParamKind::text: return text;
    case ParamKind::inputPath:
    case ParamKind::outputPath:
      // a hint like every other kind's (diagnostics promise one per error)
      if (text.empty()) throw ParamError("the path is empty", "'" + name_ + "' is " + typeDescription());
      return text;
    case ParamKind::length: {
      if (text == "auto") {
        if (!autoAllowed())
          throw ParamError("'" + name_ + "' does not take auto", "give a number or 'N spacing'");
        return Length{0, LengthUnit::automatic};
      }
      const auto [number, written] = splitLength(text);
      const std::string unit = lengthUnitName(written, bareUnit_ == LengthUnit::pixels);
      LengthUnit parsedUnit = bareUnit_;
      if (unit == "pixels" && bareUnit_ == LengthUnit::pixels) parsedUnit = LengthUnit::pixels;
      else if (unit == "spacing") parsedUnit = LengthUnit::spacing;
      else if (unit == "diagonal") parsedUnit = LengthUnit::diagonal;
      else if (unit == "absolute") parsedUnit = LengthUnit::absolute;
      else if (!unit.empty()) {
        std::vector<std::string> units{"spacing", "diagonal", "absolute"};
        if (bareUnit_ == LengthUnit::pixels) units.push_back("pixels");
        std::string closest = closestMatch(unit, units);
        for (const auto& candidate : units)
          if (closest.empty() && unit.size() >= 2 && candidate.rfind(unit, 0) == 0) closest = candidate;
        throw ParamError("unknown length unit '" + echoable(written) + "'",
                         (closest.empty() ? "" : "did you mean \"" + number + " " + closest + "\"? ") + "'" + name_ +
                             "' is " + typeDescription());
      }
      return Length{parseNumber(number, false), parsedUnit};
    }
    default: break;
  }
  throw std::logic_error("unhandled parameter kind");
}

// A length as written for this parameter: a bare number in its bare unit,
// the unit spelled out otherwise.
static std::string lengthText(const Length& length, LengthUnit bareUnit) {
  if (length.unit == LengthUnit::automatic) return "auto";
  if (length.unit == bareUnit) return formatNumber(length.value);
  return formatNumber(length.value) + " " + unitName(length.unit);
}

nlohmann::json Param::toJson(const ParamValue& value) const {
  return std::visit(
      [&](const auto& typed) -> nlohmann::json {
        using T = std::decay_t<decltype(typed)>;
        if constexpr (std::is_same_v<T, Length>) return lengthText(typed, bareUnit_);
        else return typed;
      },
      value);
}

std::string Param::toText(const ParamValue& value) const {
  return std::visit(
      [&](const auto& typed) -> std::string {
        using T = std::decay_t<decltype(typed)>;
        if constexpr (std::is_same_v<T, Length>) return lengthText(typed, bareUnit_);
        else if constexpr (std::is_same_v<T, std::string>) return typed;
        else if constexpr (std::is_same_v<T, bool>) return typed ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::int64_t>) return std::to_string(typed);
        else if constexpr (std::is_same_v<T, double>) return formatNumber(typed);
        else {
          if constexpr (std::is_same_v<T, std::vector<double>>)
            for (const auto& [name, values] : presets_)
              if (values == typed) return name;
          std::string list = "[";
          for (const auto& item : typed) {
            if (list.size() > 1) list += ", ";
            if constexpr (std::is_same_v<std::decay_t<decltype(item)>, double>) list += formatNumber(item);
            else if constexpr (std::is_same_v<std::decay_t<decltype(item)>, std::int64_t>) list += std::to_string(item);
            else list += item;
          }
          return list + "]";
        }
      },
      value);
}

}  // namespace pcflow
