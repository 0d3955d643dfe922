#include "io/artefacts/energy_plan_summary.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace tideplan {
namespace {

// Attribute name, field, what it is: one table for writing and reading.
struct Field {
  const char* name;
  double EnergyPlan::*value;
};
const std::vector<Field>& fields() {
  static const std::vector<Field> f = {
      {"x", &EnergyPlan::x_m},
      {"y", &EnergyPlan::y_m},
      {"departure", &EnergyPlan::departure},  // seconds since 1970
      {"predicted_energy_j", &EnergyPlan::predicted_j},
      {"flown_energy_j", &EnergyPlan::used_j},
      {"flown_travel_time_s", &EnergyPlan::travel_s},
      {"min_speed_mps", &EnergyPlan::min_speed_mps},
      {"max_speed_mps", &EnergyPlan::max_speed_mps},
      {"time_weight_j_per_s", &EnergyPlan::time_weight_j_per_s},
      {"time_plan_departure", &EnergyPlan::time_plan_departure},
      {"time_plan_travel_time_s", &EnergyPlan::time_plan_s},
      {"time_plan_energy_j", &EnergyPlan::time_plan_j},
  };
  return f;
}

}  // namespace

void define_energy_plan(NcFile& nc, const EnergyPlan& e) {
  for (const Field& f : fields()) nc.put_att("", std::string("energy_plan_") + f.name, e.*(f.value));
  nc.put_att("", "energy_plan_candidate_cells", double(e.candidates));
  nc.put_att("", "energy_plan_cell", std::vector<double>{double(e.i), double(e.j)});
  if (e.battery_wh) nc.put_att("", "energy_plan_battery_wh", *e.battery_wh);
  // The trade-off: one entry per time weight in each attribute.
  std::vector<double> w, dep, T, J;
  for (const ParetoPoint& q : e.pareto)
    w.push_back(q.time_weight_j_per_s), dep.push_back(q.departure), T.push_back(q.travel_s), J.push_back(q.energy_j);
  nc.put_att("", "energy_pareto_time_weight_j_per_s", w);
  nc.put_att("", "energy_pareto_departure", dep);
  nc.put_att("", "energy_pareto_travel_time_s", T);
  nc.put_att("", "energy_pareto_energy_j", J);
}

std::optional<EnergyPlan> read_energy_plan(const NcFile& nc) {
  if (!nc.number_att("", "energy_plan_x")) return std::nullopt;
  EnergyPlan e;
  for (const Field& f : fields()) {
    const auto v = nc.number_att("", std::string("energy_plan_") + f.name);
    if (!v) nc.fail(std::string("global attribute 'energy_plan_") + f.name + "' missing");
    e.*(f.value) = *v;
  }
  e.candidates = static_cast<std::size_t>(nc.number_att("", "energy_plan_candidate_cells").value_or(0));
  const std::vector<double> cell = nc.numbers_att("", "energy_plan_cell");
  if (cell.size() != 2) nc.fail("global attribute 'energy_plan_cell' must hold the cell's i and j");
  e.i = static_cast<int>(cell[0]), e.j = static_cast<int>(cell[1]);
  e.battery_wh = nc.number_att("", "energy_plan_battery_wh");
  const auto w = nc.numbers_att("", "energy_pareto_time_weight_j_per_s"), dep = nc.numbers_att("", "energy_pareto_departure");
  const auto T = nc.numbers_att("", "energy_pareto_travel_time_s"), J = nc.numbers_att("", "energy_pareto_energy_j");
  if (dep.size() != w.size() || T.size() != w.size() || J.size() != w.size())
    nc.fail("global attributes 'energy_pareto_*' must have one entry per time weight");
  for (std::size_t k = 0; k < w.size(); ++k) e.pareto.push_back({w[k], dep[k], T[k], J[k]});
  return e;
}

}  // namespace tideplan
