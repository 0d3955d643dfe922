#include "io/artefacts/ensemble_artefact.hpp"

#include <vector>

#include "io/atomic_output.hpp"
#include "io/cf_time.hpp"

namespace tideplan {
namespace {

struct Field {
  const char* name;
  const char* long_name;
  const char* units;
  std::vector<float> EnsembleValueStatistics::*values;
};

const std::vector<Field>& fields() {
  using E = EnsembleValueStatistics;
  static const std::vector<Field> f{
      {"value_mean", "mean over the members of the least time to the target (missing where a member cannot arrive)", "s", &E::mean_s},
      {"value_spread", "standard deviation over the members of the least time to the target", "s", &E::spread_s},
      {"value_p90", "90th percentile over the members (nearest rank) of the least time to the target", "s", &E::p90_s},
      {"value_worst", "largest least time to the target over the members", "s", &E::worst_s},
      {"arrive_probability", "fraction of the members that reach the target by the horizon", "1", &E::arrive_probability},
      {"deadline_probability", "fraction of the members that reach the target by the deadline", "1", &E::deadline_probability},
  };
  return f;
}

}  // namespace

void write_ensemble(const std::filesystem::path& path, const EnsembleValueStatistics& s, const std::string& crs_wkt,
                    const Provenance& prov) {
  AtomicOutput out(path);
  {
    NcFile nc = NcFile::create(out.temporary());
    Provenance p = prov;
    if (p.title.empty()) p.title = "tideplan ensemble: statistics of the value function over the members";
    write_global_attributes(nc, p);
    nc.put_att("", "members", double(s.members));
    if (s.deadline) nc.put_att("", "deadline", format_iso8601(*s.deadline));
    define_time_axis(nc, "time", s.departures.size(), "departure time");
    define_plane_axes(nc, s.grid, crs_wkt);
    for (const Field& f : fields()) {
      if ((s.*f.values).empty()) continue;
      nc.define_var(f.name, NC_FLOAT, {"time", "y", "x"}, true);
      nc.put_att(f.name, "long_name", f.long_name);
      nc.put_att(f.name, "units", f.units);
      attach_grid_mapping(nc, f.name);
    }
    nc.end_definitions();
    nc.write("time", s.departures.data());
    write_plane_axes(nc, s.grid);
    for (const Field& f : fields())
      if (!(s.*f.values).empty()) nc.write(f.name, (s.*f.values).data());
    nc.close();
  }
  out.commit();
}

EnsembleValueStatistics read_ensemble(const std::filesystem::path& path) {
  const NcFile nc = NcFile::open(path);
  EnsembleValueStatistics s;
  bool flipped;
  std::string crs;
  s.grid = read_plane_axes(nc, flipped, crs, "value_mean");
  if (flipped) nc.fail("coordinate 'y' must increase in ensemble.nc");
  s.departures = nc.read_doubles("time");
  s.members = static_cast<int>(required_global_number(nc, "members"));
  if (const auto d = nc.text_att("", "deadline")) s.deadline = parse_iso8601(*d);
  const std::size_t size = s.departures.size() * s.grid.size();
  for (const Field& f : fields()) {
    if (!nc.has_var(f.name)) continue;
    s.*f.values = nc.read_floats(f.name);
    if ((s.*f.values).size() != size) nc.fail("variable '" + std::string(f.name) + "' must have dimensions (time, y, x)");
  }
  return s;
}

}  // namespace tideplan
