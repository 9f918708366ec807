// graph/table.hpp: the report formats (markdown, CSV, JSON), and Table as a
// value (serialization, digest, compare).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "pcflow/graph/table.hpp"

using namespace pcflow;

namespace {

Table errorsTable() {
  Table table({"column", "metric", "value"});
  table.addRow({std::string("normal"), std::string("rms_angle_deg"), 1.25});
  table.addRow({std::string("kmin"), std::string("rmse_abs"), 0.000123456789});
  table.addRow({std::string("count"), std::string("n"), 1000.0});
  return table;
}

std::string bytesOf(const Table& table) {
  ByteWriter out;
  serializeValue(table, out);
  return out.release();
}

Table readBack(const std::string& bytes) {
  ByteReader in(bytes);
  auto value = deserializeValue(TypeTag<Table>{}, in);
  in.expectEnd();
  return *std::static_pointer_cast<const Table>(value);
}

}  // namespace

TEST_CASE("Table: rows must match the header, cells are found by column name", "[graph]") {
  Table table = errorsTable();
  CHECK_THROWS_WITH(table.addRow({1.0}), "table row has 1 cells; the header has 3");
  CHECK(table.number(0, "value") == 1.25);
  CHECK(std::get<std::string>(table.at(1, "column")) == "kmin");
  CHECK(table.columnIndex("metric") == 1);
  CHECK_THROWS_WITH(table.columnIndex("error"), "table has no column 'error'");
  CHECK_THROWS_WITH(table.number(0, "column"), "table cell 'column' of row 0 is text, not a number");
  CHECK_THROWS_AS(table.at(3, "value"), std::out_of_range);
}

TEST_CASE("Table markdown: every column padded to its widest cell, numbers readable", "[graph]") {
  const std::string markdown = formatTable(errorsTable(), TableFormat::markdown);
  // widths: column 6 ("normal"), metric 13 ("rms_angle_deg"), value 9 ("0.000123457")
  CHECK(markdown ==
        "| column | metric        | value       |\n"
        "|--------|---------------|-------------|\n"
        "| normal | rms_angle_deg | 1.25        |\n"
        "| kmin   | rmse_abs      | 0.000123457 |\n"
        "| count  | n             | 1000        |\n");
  // a header narrower than 3 still gets a valid separator row
  Table narrow({"a"});
  narrow.addRow({2.0});
  CHECK(formatTable(narrow, TableFormat::markdown) == "| a   |\n|-----|\n| 2   |\n");
}

TEST_CASE("Table CSV: commas, quotes and newlines are quoted, numbers exact", "[graph]") {
  Table table({"name", "note, with comma", "value"});
  table.addRow({std::string("plain"), std::string("say \"hi\""), 0.1});
  table.addRow({std::string("a,b"), std::string("two\nlines"), 1e20});
  CHECK(formatTable(table, TableFormat::csv) ==
        "name,\"note, with comma\",value\n"
        "plain,\"say \"\"hi\"\"\",0.10000000000000001\n"
        "\"a,b\",\"two\nlines\",1e+20\n");
}

TEST_CASE("Table JSON: each row keeps the header's column order", "[graph]") {
  Table table({"zeta", "alpha", "mid"});
  table.addRow({1.0, std::string("x"), 2.5});
  const nlohmann::ordered_json document = nlohmann::ordered_json::parse(formatTable(table, TableFormat::json));
  CHECK(document["columns"] == nlohmann::ordered_json::array({"zeta", "alpha", "mid"}));
  REQUIRE(document["rows"].size() == 1);
  std::vector<std::string> keys;
  for (const auto& [key, value] : document["rows"][0].items()) keys.push_back(key);
  CHECK(keys == std::vector<std::string>{"zeta", "alpha", "mid"});  // not sorted alphabetically
  CHECK(document["rows"][0]["mid"] == 2.5);
  CHECK(document["rows"][0]["alpha"] == "x");
}

TEST_CASE("Table formats render NaN and infinities without breaking the format", "[graph]") {
  Table table({"metric", "value"});
  table.addRow({std::string("undefined"), std::nan("")});
  table.addRow({std::string("overflow"), std::numeric_limits<double>::infinity()});
  table.addRow({std::string("underflow"), -std::numeric_limits<double>::infinity()});
  // JSON has no NaN: the document must still parse, with the values as text
  const std::string json = formatTable(table, TableFormat::json);
  const nlohmann::json document = nlohmann::json::parse(json);
  CHECK(document["rows"][0]["value"] == "nan");
  CHECK(document["rows"][1]["value"] == "inf");
  CHECK(document["rows"][2]["value"] == "-inf");
  CHECK(formatTable(table, TableFormat::csv) == "metric,value\nundefined,nan\noverflow,inf\nunderflow,-inf\n");
  CHECK_THAT(formatTable(table, TableFormat::markdown), Catch::Contains("| undefined | nan   |"));
  // the summary is JSON too
  CHECK(summarizeValue(table)["rows"][0][1] == "nan");
}

TEST_CASE("Table formats are chosen by name", "[graph]") {
  CHECK(parseTableFormat("markdown") == TableFormat::markdown);
  CHECK(parseTableFormat("csv") == TableFormat::csv);
  CHECK(parseTableFormat("json") == TableFormat::json);
  CHECK_THROWS_WITH(parseTableFormat("html"), "unknown table format 'html' (markdown, csv, json)");
}

TEST_CASE("Table: serialize then deserialize gives an equal table and digest", "[graph]") {
  for (const Table& table : {errorsTable(), Table(), Table({"only"})}) {
    const Table back = readBack(bytesOf(table));
    CHECK(back.header() == table.header());
    CHECK(back.rows() == table.rows());
    CHECK(digestValue(back) == digestValue(table));
    CHECK(compareValues(table, back, {}).equal);
  }
}

TEST_CASE("Table: the digest changes with any cell, header or cell kind", "[graph]") {
  const Digest reference = digestValue(errorsTable());
  Table value = Table({"column", "metric", "value"});
  value.addRow({std::string("normal"), std::string("rms_angle_deg"), 1.25000001});
  value.addRow({std::string("kmin"), std::string("rmse_abs"), 0.000123456789});
  value.addRow({std::string("count"), std::string("n"), 1000.0});
  CHECK(digestValue(value) != reference);

  Table header = Table({"column", "metric", "values"});
  const Table rows = errorsTable();
  for (const auto& row : rows.rows()) header.addRow(row);
  CHECK(digestValue(header) != reference);

  // the number 1000 and the text "1000" are different cells
  Table kind = Table({"column", "metric", "value"});
  kind.addRow({std::string("normal"), std::string("rms_angle_deg"), 1.25});
  kind.addRow({std::string("kmin"), std::string("rmse_abs"), 0.000123456789});
  kind.addRow({std::string("count"), std::string("n"), std::string("1000")});
  CHECK(digestValue(kind) != reference);
  CHECK_FALSE(compareValues(errorsTable(), kind, {}).equal);
}

TEST_CASE("Table: truncated or inconsistent bytes throw CorruptData", "[graph]") {
  const std::string bytes = bytesOf(errorsTable());
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    INFO("prefix of " << size << " of " << bytes.size() << " bytes");
    ByteReader in(std::string_view(bytes).substr(0, size));
    CHECK_THROWS_AS(deserializeValue(TypeTag<Table>{}, in), CorruptData);
  }
  auto withCount = [&](std::string corrupt, std::size_t at, std::uint64_t count) {
    std::memcpy(corrupt.data() + at, &count, sizeof count);
    return corrupt;
  };
  CHECK_THROWS_AS(readBack(withCount(bytes, 0, std::uint64_t{1} << 62)), CorruptData);  // columns
  CHECK_THROWS_AS(readBack(withCount(bytes, 8, std::uint64_t{1} << 62)), CorruptData);  // first name
  // the row count: after 3 names ("column", "metric", "value")
  const std::size_t rowsAt = 8 + (8 + 6) + (8 + 6) + (8 + 5);
  CHECK_THROWS_AS(readBack(withCount(bytes, rowsAt, std::uint64_t{1} << 62)), CorruptData);
  // a table without columns has rows without bytes: a huge row count must
  // still be refused rather than looping and allocating
  CHECK_THROWS_AS(readBack(withCount(bytesOf(Table()), 8, std::uint64_t{1} << 62)), CorruptData);
  // an unknown cell kind
  std::string badKind = bytes;
  badKind[rowsAt + 8] = 7;
  CHECK_THROWS_WITH(readBack(badKind), "unknown table cell kind");
}

TEST_CASE("Table compare: numbers within the relative tolerance, text exactly", "[graph]") {
  const Table expected = errorsTable();
  auto withValue = [](double value) {
    Table table({"column", "metric", "value"});
    table.addRow({std::string("normal"), std::string("rms_angle_deg"), value});
    table.addRow({std::string("kmin"), std::string("rmse_abs"), 0.000123456789});
    table.addRow({std::string("count"), std::string("n"), 1000.0});
    return table;
  };
  // 1.25 * (1 + 1e-10): inside the default relative 1e-9
  CHECK(compareValues(expected, withValue(1.25 * (1 + 1e-10)), {}).equal);
  const CompareReport off = compareValues(expected, withValue(1.26), {});
  REQUIRE_FALSE(off.equal);
  REQUIRE(off.differences.size() == 1);
  CHECK(off.differences[0] == "table row 0, column 'value': expected 1.25, got 1.26");
  CompareTolerance loose;
  loose.relative = 0.01;  // |1.25 - 1.26| = 0.01 <= 0.01 * 1.26
  CHECK(compareValues(expected, withValue(1.26), loose).equal);
  // NaN matches NaN only
  CHECK(compareValues(withValue(std::nan("")), withValue(std::nan("")), {}).equal);
  CHECK_FALSE(compareValues(expected, withValue(std::nan("")), {}).equal);

  Table text({"column", "metric", "value"});
  text.addRow({std::string("Normal"), std::string("rms_angle_deg"), 1.25});
  text.addRow({std::string("kmin"), std::string("rmse_abs"), 0.000123456789});
  text.addRow({std::string("count"), std::string("n"), 1000.0});
  const CompareReport textReport = compareValues(expected, text, {});
  REQUIRE(textReport.differences.size() == 1);
  CHECK(textReport.differences[0] == "table row 0, column 'column': expected normal, got Normal");

  CHECK(compareValues(expected, Table({"column", "metric"}), {}).differences[0] == "table columns differ");
  CHECK(compareValues(expected, Table({"column", "metric", "value"}), {}).differences[0] ==
        "table rows: expected 3, got 0");
}
