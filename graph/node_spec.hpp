// The schema of a node type: ports, parameters, version and documentation.
// Validation, `pcflow describe`, docs/nodes.md and cache keys all read it.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pcflow/graph/param.hpp"
#include "pcflow/graph/type_info.hpp"

namespace pcflow {

// A column of an output that grades other columns of the same output point by
// point: 0 stable, 1 unstable, 2 undefined (docs/attributes.md). Declared by
// the producer, so a consumer (Compare) finds the status of an estimate
// without knowing which node made it.
struct StatusRole {
  std::string column;             // the status column, e.g. frame_status
  std::vector<std::string> of{};  // the columns it grades, e.g. normal
};

// `needs`, `needsFor` and `adds` name a PointCloud port's columns, or a Mesh
// port's vertex columns; the loader follows both kinds along the wires.
struct PortOptions {
  std::vector<std::string> needs{};  // columns the input must carry
  // Columns needed under some parameters only (CurvatureEstimator's methods
  // that read oriented normals), checked at load time like `needs`.
  std::function<std::vector<std::string>(const ParamValues&)> needsFor{};
  std::vector<std::string> adds{};   // columns the output adds (or rewrites)
  // Status columns among `adds`, and the columns of `adds` each grades.
  std::vector<StatusRole> status{};
  // The input whose columns flow through to this output. Empty: the input of
  // the same name, when there is one of the output's type.
  std::string passes{};
  // Inputs: vector columns that must have consistent signs (BallPivot's
  // `normal`), checked at load time where the loader knows who made them.
  std::vector<std::string> needsOriented{};
  // Outputs: columns of `adds` whose signs mean nothing (PCAFrame's
  // `normal`); with signsFromInput, only when the passed input does not
  // carry the column with its signs (a node that takes the input's signs).
  std::vector<std::string> unoriented{};
  bool signsFromInput = false;
  bool optional = false;  // an input that may stay unwired
  bool multiple = false;  // an input that takes a list of wires
  std::string doc{};
};

struct PortSpec {
  std::string name;
  const TypeInfo* type = nullptr;
  PortOptions options;

  std::string typeName() const { return std::string(type->name()); }
  // The status column this output declares for `column`; nullptr when none.
  const std::string* statusOf(std::string_view column) const;
  // Whether the port's values carry named columns (PortOptions::needs, adds):
  // a PointCloud's columns, a Mesh's vertex columns.
  bool carriesColumns() const;
};

// Columns an output will carry, computed before anything runs from the
// node's parameters and the columns of its passed input (nullopt when those
// are unknown): ReadPoints and ReadMesh read the file header, AttachColumns
// adds the columns it names. Returns nullopt when it cannot tell; throws
// std::exception when the parameters are unusable (a missing file), which the
// loader reports as a pipeline error.
using ColumnProbe = std::function<std::optional<std::vector<std::string>>(
    const ParamValues& params, const std::optional<std::vector<std::string>>& passedColumns)>;

class NodeSpec {
 public:
  NodeSpec(std::string type, std::string summary);

  NodeSpec& version(int value);
  NodeSpec& category(std::string name);
  NodeSpec& input(std::string name, const TypeInfo& type, PortOptions options = {});
  NodeSpec& output(std::string name, const TypeInfo& type, PortOptions options = {});
  NodeSpec& param(Param param);
  // The node cannot promise the same output for the same inputs: never cached.
  NodeSpec& nondeterministic();
  NodeSpec& probeColumns(std::string outputPort, ColumnProbe probe);
  // Optional inputs of which at least one must be wired (Render: points or mesh).
  NodeSpec& requireAnyInput(std::vector<std::string> names);
  NodeSpec& doc(std::string markdown);  // longer description for the node reference

  const std::string& type() const { return type_; }
  const std::string& summary() const { return summary_; }
  int implementationVersion() const { return version_; }
  const std::string& categoryName() const { return category_; }
  const std::vector<PortSpec>& inputs() const { return inputs_; }
  const std::vector<PortSpec>& outputs() const { return outputs_; }
  const std::vector<Param>& params() const { return params_; }
  bool deterministic() const { return deterministic_; }
  bool isSink() const { return outputs_.empty(); }
  const std::string& docText() const { return doc_; }
  const PortSpec* findInput(std::string_view name) const;
  const PortSpec* findOutput(std::string_view name) const;
  const Param* findParam(std::string_view name) const;
  std::vector<std::string> inputNames() const;
  std::vector<std::string> outputNames() const;
  std::vector<std::string> paramNames() const;
  // The input whose columns flow into `output` (see PortOptions::passes).
  const PortSpec* passedInput(const PortSpec& output) const;
  const ColumnProbe* columnProbe(std::string_view outputPort) const;
  const std::vector<std::string>& anyInputRequired() const { return anyInput_; }

 private:
  std::string type_, summary_, category_ = "other", doc_;
  int version_ = 1;
  std::vector<PortSpec> inputs_, outputs_;
  std::vector<Param> params_;
  std::vector<std::string> anyInput_;
  bool deterministic_ = true;
  std::vector<std::pair<std::string, ColumnProbe>> probes_;
};

}  // namespace pcflow
