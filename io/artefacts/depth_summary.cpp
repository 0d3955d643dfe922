#include "io/artefacts/depth_summary.hpp"

#include <string>
#include <vector>

namespace tideplan {
namespace {

// Attribute name and field: one table for writing and reading.
struct Field {
  const char* name;
  double DepthSummary::*value;
};
const std::vector<Field>& fields() {
  static const std::vector<Field> f = {
      {"vertical_speed_mps", &DepthSummary::vertical_speed_mps},
      {"median_saving_s", &DepthSummary::median_saving_s},
      {"p95_saving_s", &DepthSummary::p95_saving_s},
      {"max_saving_s", &DepthSummary::max_saving_s},
      {"max_saving_share", &DepthSummary::max_saving_share},
      {"median_vs_depth_average_s", &DepthSummary::median_vs_average_s},
  };
  return f;
}
// The depth plan's, present when it was planned.
const std::vector<Field>& plan_fields() {
  static const std::vector<Field> f = {
      {"x", &DepthSummary::x_m},
      {"y", &DepthSummary::y_m},
      {"departure", &DepthSummary::departure},
      {"start_depth_m", &DepthSummary::start_depth_m},
      {"predicted_s", &DepthSummary::predicted_s},
      {"flown_s", &DepthSummary::flown_s},
      {"fixed_depth_m", &DepthSummary::fixed_depth_m},
      {"fixed_departure", &DepthSummary::fixed_departure},
      {"fixed_s", &DepthSummary::fixed_s},
  };
  return f;
}

}  // namespace

void define_depth_summary(NcFile& nc, const DepthSummary& d) {
  nc.put_att("", "depth_travel_depths_m", d.depths_m);
  for (const Field& f : fields()) nc.put_att("", std::string("depth_") + f.name, d.*(f.value));
  nc.put_att("", "depth_cells", double(d.cells));
  nc.put_att("", "depth_cells_saving_minute", double(d.cells_saving_minute));
  nc.put_att("", "depth_cells_depth_average_off_minute", double(d.cells_average_off_minute));
  nc.put_att("", "depth_max_saving_cell", std::vector<double>{double(d.max_saving_i), double(d.max_saving_j)});
  nc.put_att("", "depth_cells_starting_at", std::vector<double>(d.cells_starting_at.begin(), d.cells_starting_at.end()));
  if (!d.planned) return;
  for (const Field& f : plan_fields()) nc.put_att("", std::string("depth_plan_") + f.name, d.*(f.value));
  nc.put_att("", "depth_plan_depth_changes", double(d.depth_changes));
}

std::optional<DepthSummary> read_depth_summary(const NcFile& nc) {
  if (!nc.number_att("", "depth_cells")) return std::nullopt;
  DepthSummary d;
  d.depths_m = nc.numbers_att("", "depth_travel_depths_m");
  for (const Field& f : fields()) {
    const auto v = nc.number_att("", std::string("depth_") + f.name);
    if (!v) nc.fail(std::string("global attribute 'depth_") + f.name + "' missing");
    d.*(f.value) = *v;
  }
  d.cells = static_cast<std::size_t>(*nc.number_att("", "depth_cells"));
  d.cells_saving_minute = static_cast<std::size_t>(nc.number_att("", "depth_cells_saving_minute").value_or(0));
  d.cells_average_off_minute = static_cast<std::size_t>(nc.number_att("", "depth_cells_depth_average_off_minute").value_or(0));
  const std::vector<double> cell = nc.numbers_att("", "depth_max_saving_cell");
  if (cell.size() != 2) nc.fail("global attribute 'depth_max_saving_cell' must hold the cell's i and j");
  d.max_saving_i = static_cast<int>(cell[0]), d.max_saving_j = static_cast<int>(cell[1]);
  const std::vector<double> at = nc.numbers_att("", "depth_cells_starting_at");
  if (at.size() != d.depths_m.size()) nc.fail("global attribute 'depth_cells_starting_at' must have one entry per depth");
  for (double c : at) d.cells_starting_at.push_back(static_cast<std::size_t>(c));
  d.planned = nc.number_att("", "depth_plan_x").has_value();
  for (const Field& f : plan_fields()) {
    if (!d.planned) break;
    const auto v = nc.number_att("", std::string("depth_plan_") + f.name);
    if (!v) nc.fail(std::string("global attribute 'depth_plan_") + f.name + "' missing");
    d.*(f.value) = *v;
  }
  d.depth_changes = static_cast<int>(nc.number_att("", "depth_plan_depth_changes").value_or(0));
  return d;
}

}  // namespace tideplan
