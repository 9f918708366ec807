#include "pcflow/nodes/fit_columns.hpp"

#include "pcflow/geometry/kernels.hpp"

namespace pcflow::nodes {

std::vector<std::string> kernelChoices(std::vector<std::string> extra) {
  for (auto name : kernelNames) extra.emplace_back(name);
  return extra;
}

Column fitStatusColumn(NodeContext& context, std::string name, std::span<const FitStatus> status,
                       std::string_view what, std::string_view consequence) {
  std::vector<std::uint8_t> codes(status.size());
  std::size_t undefined = 0;
  for (std::size_t i = 0; i < status.size(); ++i) {
    codes[i] = static_cast<std::uint8_t>(status[i]);
    undefined += status[i] == FitStatus::undefined;
  }
  if (undefined)
    context.warn(std::to_string(undefined) + " of " + std::to_string(status.size()) + " " + std::string(what) +
                 " are undefined (" + std::string(consequence) + ")");
  return Column::typed(std::move(name), 1, std::move(codes));
}

}  // namespace pcflow::nodes
