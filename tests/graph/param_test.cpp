// graph/param.hpp: every parameter kind parses what it should, rejects what
// it should with a message and a hint, and its canonical forms read back.
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "pcflow/graph/param.hpp"

using namespace pcflow;

namespace {

ParamText scalarText(std::string text) {
  ParamText written;
  written.scalar = std::move(text);
  return written;
}

ParamText listText(std::vector<std::string> items) {
  ParamText written;
  written.isList = true;
  written.items = std::move(items);
  return written;
}

// The ParamError a value raises; fails the test when it parses.
ParamError parseError(const Param& param, const ParamText& written) {
  try {
    param.parse(written);
  } catch (const ParamError& error) {
    return error;
  }
  FAIL("'" << (written.isList ? "[list]" : written.scalar) << "' parsed for " << param.name());
  return ParamError("unreachable");
}

}  // namespace

TEST_CASE("integers accept whole numbers in any notation and reject fractions", "[graph]") {
  const Param k = Param::integer("k");
  CHECK(std::get<std::int64_t>(k.parse(scalarText("16"))) == 16);
  CHECK(std::get<std::int64_t>(k.parse(scalarText("1e3"))) == 1000);
  CHECK(std::get<std::int64_t>(k.parse(scalarText("+7"))) == 7);
  CHECK(std::get<std::int64_t>(k.parse(scalarText(" -3 "))) == -3);

  const ParamError fraction = parseError(k, scalarText("16.5"));
  CHECK_THAT(fraction.what(), Catch::Contains("expected an integer") && Catch::Contains("16.5"));
  CHECK_THAT(fraction.hint(), Catch::Contains("'k' is integer"));
  CHECK_THAT(parseError(k, scalarText("sixteen")).what(), Catch::Contains("expected an integer"));
  CHECK_THAT(parseError(k, scalarText("")).what(), Catch::Contains("expected an integer"));
  CHECK_THAT(parseError(k, scalarText("16 points")).what(), Catch::Contains("expected an integer"));
  // beyond 2^53 a double no longer holds every integer exactly
  CHECK_THAT(parseError(k, scalarText("1e17")).what(), Catch::Contains("expected an integer"));
}

TEST_CASE("reals accept decimal and exponent forms and reject nan and inf", "[graph]") {
  const Param sigma = Param::real("sigma");
  CHECK(std::get<double>(sigma.parse(scalarText("0.25"))) == 0.25);
  CHECK(std::get<double>(sigma.parse(scalarText("2.5e-3"))) == 2.5e-3);
  CHECK(std::get<double>(sigma.parse(scalarText("-1"))) == -1.0);
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "infinity", "1e400", "0.5x", "1,5"}) {
    INFO(bad);
    const ParamError error = parseError(sigma, scalarText(bad));
    CHECK_THAT(error.what(), Catch::Contains("expected a number"));
    CHECK_THAT(error.hint(), Catch::Contains("'sigma' is real"));
  }
}

TEST_CASE("booleans take true/false, yes/no, on/off in any case, and nothing else", "[graph]") {
  const Param flag = Param::boolean("include_self");
  for (const char* yes : {"true", "True", "YES", "on"}) CHECK(std::get<bool>(flag.parse(scalarText(yes))));
  for (const char* no : {"false", "FALSE", "no", "Off"}) CHECK_FALSE(std::get<bool>(flag.parse(scalarText(no))));
  for (const char* bad : {"1", "0", "y", "maybe", ""}) {
    INFO(bad);
    const ParamError error = parseError(flag, scalarText(bad));
    CHECK_THAT(error.what(), Catch::Contains("expected true or false"));
    CHECK_THAT(error.hint(), Catch::Contains("'include_self' is boolean"));
  }
}

TEST_CASE("choices accept listed values only, suggesting the closest", "[graph]") {
  const Param kernel = Param::choice("kernel", {"constant", "gaussian", "biweight"});
  CHECK(std::get<std::string>(kernel.parse(scalarText("gaussian"))) == "gaussian");

  const ParamError typo = parseError(kernel, scalarText("gausian"));
  CHECK_THAT(typo.what(), Catch::Contains("'gausian' is not a valid kernel"));
  CHECK(typo.hint() == "did you mean \"gaussian\"?");
  // case matters: the schema's spelling is the only one
  CHECK(parseError(kernel, scalarText("Gaussian")).hint() == "did you mean \"gaussian\"?");
  // nothing close: the hint lists every valid value
  CHECK(parseError(kernel, scalarText("epanechnikov")).hint() == "valid values: constant, gaussian, biweight");
}

TEST_CASE("text and paths keep their text, paths must not be empty", "[graph]") {
  CHECK(std::get<std::string>(Param::text("label").parse(scalarText("a b"))) == "a b");
  CHECK(std::get<std::string>(Param::inputPath("path").parse(scalarText("data/in.ply"))) == "data/in.ply");
  const ParamError empty = parseError(Param::outputPath("path"), scalarText("  "));
  CHECK_THAT(empty.what(), Catch::Contains("the path is empty"));
  CHECK_THAT(empty.hint(), Catch::Contains("'path' is path (written)"));
  CHECK_THAT(parseError(Param::text("label"), listText({"a", "b"})).what(),
             Catch::Contains("expected a single value, got a list"));
}

TEST_CASE("lengths take a number with a unit, or auto where allowed", "[graph]") {
  Param radius = Param::length("radius").above(0);
  CHECK(std::get<Length>(radius.parse(scalarText("0.02"))) == Length{0.02, LengthUnit::absolute});
  CHECK(std::get<Length>(radius.parse(scalarText("2 spacing"))) == Length{2, LengthUnit::spacing});
  CHECK(std::get<Length>(radius.parse(scalarText("  1.5   spacing "))) == Length{1.5, LengthUnit::spacing});
  CHECK(std::get<Length>(radius.parse(scalarText("0.01 diagonal"))) == Length{0.01, LengthUnit::diagonal});
  CHECK(std::get<Length>(radius.parse(scalarText("3 absolute"))) == Length{3, LengthUnit::absolute});

  const ParamError noAuto = parseError(radius, scalarText("auto"));
  CHECK_THAT(noAuto.what(), Catch::Contains("'radius' does not take auto"));
  CHECK_THAT(noAuto.hint(), Catch::Contains("spacing"));
  radius.allowAuto("about 30 neighbors");
  CHECK(std::get<Length>(radius.parse(scalarText("auto"))).unit == LengthUnit::automatic);

  const ParamError unit = parseError(radius, scalarText("2 spacng"));
  CHECK_THAT(unit.what(), Catch::Contains("unknown length unit 'spacng'"));
  CHECK_THAT(unit.hint(), Catch::StartsWith("did you mean \"2 spacing\"?"));
  CHECK_THAT(parseError(radius, scalarText("two spacing")).what(), Catch::Contains("expected a number"));
  CHECK_THAT(parseError(radius, scalarText("spacing")).what(), Catch::Contains("expected a number"));
  // the range applies to the number, whatever its unit
  CHECK_THAT(parseError(radius, scalarText("0 spacing")).hint(), Catch::Contains("'radius' must be > 0"));
  CHECK_THAT(parseError(radius, scalarText("-1")).what(), Catch::Contains("out of range"));
}

TEST_CASE("lengths read the spellings that can mean one thing only, and show the forms for the others", "[graph]") {
  const Param radius = Param::length("radius").above(0).allowAuto("about 30 neighbors");
  // no space, plurals, any case
  CHECK(std::get<Length>(radius.parse(scalarText("0.5spacing"))) == Length{0.5, LengthUnit::spacing});
  CHECK(std::get<Length>(radius.parse(scalarText("2 spacings"))) == Length{2, LengthUnit::spacing});
  CHECK(std::get<Length>(radius.parse(scalarText("1e-3diagonal"))) == Length{1e-3, LengthUnit::diagonal});
  CHECK(std::get<Length>(radius.parse(scalarText("0.1 Diagonals"))) == Length{0.1, LengthUnit::diagonal});
  CHECK(std::get<Length>(radius.parse(scalarText("+3 Spacing"))) == Length{3, LengthUnit::spacing});
  // an abbreviation is refused, with the full form and every accepted one
  const ParamError diag = parseError(radius, scalarText("1 diag"));
  CHECK_THAT(diag.what(), Catch::Contains("unknown length unit 'diag'"));
  CHECK_THAT(diag.hint(), Catch::StartsWith("did you mean \"1 diagonal\"?") &&
                              Catch::Contains("N | N spacing | N diagonal | auto"));
  const ParamError glued = parseError(radius, scalarText("2sp"));
  CHECK_THAT(glued.hint(), Catch::StartsWith("did you mean \"2 spacing\"?"));
  const ParamError unknown = parseError(radius, scalarText("1 furlong"));
  CHECK_THAT(unknown.hint(), Catch::StartsWith("'radius' is length") && Catch::Contains("N spacing"));
  // pixels only where the parameter takes them
  CHECK_THAT(parseError(radius, scalarText("3 pixels")).what(), Catch::Contains("unknown length unit 'pixels'"));
  const Param size = Param::length("size", LengthUnit::pixels).above(0);
  CHECK(std::get<Length>(size.parse(scalarText("3pixels"))) == Length{3, LengthUnit::pixels});
  CHECK(std::get<Length>(size.parse(scalarText("1 pixel"))) == Length{1, LengthUnit::pixels});
  CHECK(std::get<Length>(size.parse(scalarText("2spacing"))) == Length{2, LengthUnit::spacing});
}

TEST_CASE("a length with a diagonal bare unit reads plain numbers as fractions of the diagonal", "[graph]") {
  const Param sigma = Param::length("position_sigma", LengthUnit::diagonal).min(0);
  CHECK(std::get<Length>(sigma.parse(scalarText("0.01"))) == Length{0.01, LengthUnit::diagonal});
  CHECK(std::get<Length>(sigma.parse(scalarText("0.01 absolute"))) == Length{0.01, LengthUnit::absolute});
  CHECK(std::get<Length>(sigma.parse(scalarText("1 spacing"))) == Length{1, LengthUnit::spacing});
  CHECK_THAT(sigma.typeDescription(), Catch::Contains("N (x diagonal)") && Catch::Contains("N absolute"));
  // written back, the bare unit stays bare and the others are spelled out
  CHECK(sigma.toText(Length{0.01, LengthUnit::diagonal}) == "0.01");
  CHECK(sigma.toText(Length{0.5, LengthUnit::absolute}) == "0.5 absolute");
  CHECK(Param::length("r").toText(Length{0.5, LengthUnit::absolute}) == "0.5");
  CHECK(Param::length("r").toText(Length{0.01, LengthUnit::diagonal}) == "0.01 diagonal");
}

TEST_CASE("lists: a scalar is a list of one, fixed sizes are enforced, items are typed", "[graph]") {
  const Param axes = Param::reals("semi_axes").size(3).above(0);
  CHECK(std::get<std::vector<double>>(axes.parse(listText({"1", "0.5", "2e-1"}))) ==
        std::vector<double>{1, 0.5, 0.2});
  const ParamError count = parseError(axes, listText({"1", "2"}));
  CHECK_THAT(count.what(), Catch::Contains("expected 3 items, got 2"));
  CHECK_THAT(count.hint(), Catch::Contains("list of 3 of reals"));
  CHECK_THAT(parseError(axes, listText({"1", "nan", "2"})).what(), Catch::Contains("expected a number"));
  // the range applies to every item
  CHECK_THAT(parseError(axes, listText({"1", "0", "2"})).hint(), Catch::Contains("'semi_axes' must be > 0"));

  const Param ks = Param::integers("ks").min(1).max(64);
  CHECK(std::get<std::vector<std::int64_t>>(ks.parse(scalarText("8"))) == std::vector<std::int64_t>{8});
  CHECK(std::get<std::vector<std::int64_t>>(ks.parse(listText({"4", "1e1"}))) == std::vector<std::int64_t>{4, 10});
  CHECK_THAT(parseError(ks, listText({"4", "4.5"})).what(), Catch::Contains("expected an integer"));
  CHECK_THAT(parseError(ks, listText({"4", "65"})).hint(), Catch::Contains("<= 64"));

  const Param names = Param::texts("columns");
  CHECK(std::get<std::vector<std::string>>(names.parse(listText({"x", "y"}))) == std::vector<std::string>{"x", "y"});
  CHECK(std::get<std::vector<std::string>>(names.parse(listText({}))).empty());
}

TEST_CASE("ranges: min and max are inclusive, above is exclusive, and the hint names the bounds", "[graph]") {
  const Param probability = Param::real("p").min(0).max(1);
  CHECK(std::get<double>(probability.parse(scalarText("0"))) == 0.0);
  CHECK(std::get<double>(probability.parse(scalarText("1"))) == 1.0);
  const ParamError high = parseError(probability, scalarText("1.5"));
  CHECK(std::string(high.what()) == "value 1.5 is out of range");
  CHECK(high.hint() == "'p' must be >= 0 and <= 1");
  CHECK(parseError(probability, scalarText("-0.1")).hint() == "'p' must be >= 0 and <= 1");

  const Param positive = Param::integer("n").above(0);
  CHECK(std::get<std::int64_t>(positive.parse(scalarText("1"))) == 1);
  CHECK(parseError(positive, scalarText("0")).hint() == "'n' must be > 0");

  CHECK(probability.typeDescription() == "real in [0, 1]");
  CHECK(positive.typeDescription() == "integer in (0, inf)");
  CHECK(Param::integer("k").max(10).typeDescription() == "integer in (-inf, 10]");
}

TEST_CASE("canonical text and JSON of a value parse back to the same value", "[graph]") {
  struct Case {
    Param param;
    std::string written;
  };
  std::vector<Case> cases = {
      {Param::integer("k"), "16"},
      {Param::real("sigma"), "0.1"},
      {Param::real("sigma"), "1e-300"},
      {Param::real("third"), "0.33333333333333331"},
      {Param::boolean("flag"), "yes"},
      {Param::choice("kernel", {"constant", "gaussian"}), "gaussian"},
      {Param::text("label"), "a: b"},
      {Param::length("radius"), "0.02"},
      {Param::length("radius"), "2.5 spacing"},
      {Param::length("radius"), "0.1 diagonal"},
      {Param::length("radius").allowAuto("rule"), "auto"},
      {Param::length("sigma", LengthUnit::diagonal), "0.02 absolute"},
      {Param::length("sigma", LengthUnit::diagonal), "0.02"},
  };
  for (const auto& [param, written] : cases) {
    INFO(param.name() << " = " << written);
    const ParamValue value = param.parse(scalarText(written));
    CHECK(param.parse(scalarText(param.toText(value))) == value);
    const nlohmann::json json = param.toJson(value);
    const std::string jsonText = json.is_string() ? json.get<std::string>() : json.dump();
    CHECK(param.parse(scalarText(jsonText)) == value);
  }
  CHECK(Param::real("sigma").toText(0.1) == "0.1");  // shortest form, not 0.10000000000000001
  CHECK(Param::boolean("flag").toText(true) == "true");

  // lists: JSON arrays item by item, and the bracketed text form
  const Param reals = Param::reals("axes");
  const ParamValue values = reals.parse(listText({"1", "0.1", "-2.5e-7"}));
  CHECK(reals.toText(values) == "[1, 0.1, -2.5e-07]");
  std::vector<std::string> items;
  for (const auto& item : reals.toJson(values)) items.push_back(item.dump());
  CHECK(reals.parse(listText(items)) == values);
  const Param integers = Param::integers("ks");
  const ParamValue ks = integers.parse(listText({"3", "1e2"}));
  CHECK(integers.toJson(ks) == nlohmann::json::array({3, 100}));
  CHECK(integers.toText(ks) == "[3, 100]");
}

TEST_CASE("a text default is parsed once the parameter is complete", "[graph]") {
  // def("auto") comes before allowAuto(): parsing at def() time would reject it
  Param radius = Param::length("radius").def("auto").allowAuto("farthest neighbor");
  CHECK_FALSE(radius.defaultValue().has_value());  // not parsed yet
  radius.finalize();
  REQUIRE(radius.defaultValue().has_value());
  CHECK(std::get<Length>(*radius.defaultValue()).unit == LengthUnit::automatic);
  CHECK_FALSE(radius.required());

  Param spacing = Param::length("sigma").def("2 spacing").above(0);
  spacing.finalize();
  CHECK(std::get<Length>(*spacing.defaultValue()) == Length{2, LengthUnit::spacing});

  Param choice = Param::choice("kernel", {"constant", "gaussian"}).def("gaussian");
  choice.finalize();
  CHECK(std::get<std::string>(*choice.defaultValue()) == "gaussian");

  // a default that does not fit is a schema bug: std::logic_error, naming it
  Param bad = Param::length("radius").def("auto");
  CHECK_THROWS_WITH(bad.finalize(), Catch::Contains("parameter 'radius'") && Catch::Contains("bad default 'auto'"));
  Param outside = Param::integer("k").def("0").min(1);
  CHECK_THROWS_AS(outside.finalize(), std::logic_error);
}

TEST_CASE("typed defaults must match the kind, required and optional follow from them", "[graph]") {
  CHECK_THROWS_AS(Param::integer("k").def(0.5), std::logic_error);
  CHECK_THROWS_AS(Param::boolean("b").def(std::int64_t{1}), std::logic_error);
  CHECK_THROWS_AS(Param::real("r").def(true), std::logic_error);
  CHECK_THROWS_AS(Param::integer("k").allowAuto("x"), std::logic_error);
  CHECK_THROWS_AS(Param::reals("axes").def(std::vector<std::string>{"a"}), std::logic_error);
  // an integer default on a real is the same number
  CHECK(std::get<double>(*Param::real("r").def(2).defaultValue()) == 2.0);

  CHECK(Param::integer("k").required());
  CHECK_FALSE(Param::integer("k").def(3).required());
  CHECK_FALSE(Param::integer("k").optional().required());
}

TEST_CASE("closestMatch suggests near misses only, didYouMean lists the rest", "[graph]") {
  const std::vector<std::string> params = {"radius", "kernel", "iterations"};
  CHECK(closestMatch("radus", params) == "radius");
  CHECK(closestMatch("RADIUS", params) == "radius");  // case-insensitive distance
  CHECK(closestMatch("iteration", params) == "iterations");
  CHECK(closestMatch("colour", params).empty());
  CHECK(closestMatch("radius", {}).empty());
  CHECK(closestMatch("KNNN", {"KNN", "Sample", "PCAFrame"}) == "KNN");

  CHECK(didYouMean("radus", params, "parameters") == "did you mean \"radius\"?");
  CHECK(didYouMean("colour", params, "parameters") == "parameters: radius, kernel, iterations");
  CHECK(didYouMean("colour", {}, "parameters") == "there are no parameters");
}
