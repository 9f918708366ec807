// WriteTable: a Table as Markdown, CSV or JSON.
#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/graph/table.hpp"
#include "pcflow/nodes/node_list.hpp"
#include "pcflow/nodes/output_file.hpp"

namespace pcflow::nodes {

static NodeSpec writeTableSpec() {
  return NodeSpec("WriteTable", "Write a table as Markdown, CSV or JSON")
      .category("sinks")
      .version(1)
      .input("table", typeOf<Table>())
      .param(Param::outputPath("path").doc("the file to write; its folder is created"))
      .param(Param::choice("format", {"auto", "markdown", "csv", "json"}).def("auto").doc(
          "auto: from the extension (.csv, .json, otherwise markdown)"));
}

static void runWriteTable(NodeContext& context) {
  const Table& table = context.in<Table>("table");
  const std::filesystem::path path = context.text("path");
  std::string format = context.text("format");
  if (format == "auto") {
    const std::string extension = lowercaseExtension(path);
    format = extension == ".csv" ? "csv" : extension == ".json" ? "json" : "markdown";
  }
  context.throwIfCancelled();
  createOutputFolder(path);
  AtomicFile file(path);
  file.stream() << formatTable(table, parseTableFormat(format));
  context.wrote(file.commit());
}

void addWriteTable(Registry& registry) { registry.add(writeTableSpec(), runWriteTable); }

}  // namespace pcflow::nodes
