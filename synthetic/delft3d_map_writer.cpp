#include "synthetic/delft3d_map_writer.hpp"

#include <cmath>

namespace tideplan {

namespace {
std::string epoch_units(UtcSeconds epoch) {
  std::string iso = format_iso8601(epoch);  // "2018-09-10T00:00Z"
  // Delft3D writes "seconds since YYYY-MM-DD hh:mm:ss".
  const std::string date = iso.substr(0, 10), hm = iso.substr(11, 5);
  const std::string sec = iso.size() > 17 && iso[16] == ':' ? iso.substr(17, 2) : "00";
  return "seconds since " + date + " " + hm + ":" + sec;
}
}  // namespace

Delft3DMapWriter::Delft3DMapWriter(const std::filesystem::path& path, const Delft3DMapGrid& g, std::size_t times,
                                   UtcSeconds epoch, const std::map<std::string, std::string>& attributes,
                                   const VerticalStructure& layers)
    : output_(path), nc_(NcFile::create(output_.temporary())), m_(g.m), n_(g.n), epoch_(epoch), layers_(layers) {
  nc_.define_dim("time", times);
  nc_.define_dim("N", std::size_t(g.n));
  nc_.define_dim("M", std::size_t(g.m));
  nc_.define_dim("KMAXOUT_RESTR", std::size_t(layers.layers));
  nc_.define_var("time", NC_DOUBLE, {"time"});
  nc_.put_att("time", "standard_name", "time");
  nc_.put_att("time", "units", epoch_units(epoch));
  nc_.put_att("time", "calendar", "proleptic_gregorian");
  auto coord = [&](const std::string& v, const std::string& long_name, const std::string& units) {
    nc_.define_var(v, NC_DOUBLE, {"N", "M"});
    nc_.put_att(v, "long_name", long_name);
    nc_.put_att(v, "units", units);
  };
  coord("XZ", "X-coordinate of cell centres", "degrees_east");
  coord("YZ", "Y-coordinate of cell centres", "degrees_north");
  coord("XCOR", "X-coordinate of grid points (corner m+1/2, n+1/2)", "degrees_east");
  coord("YCOR", "Y-coordinate of grid points (corner m+1/2, n+1/2)", "degrees_north");
  nc_.define_var("ALFAS", NC_FLOAT, {"N", "M"});
  nc_.put_att("ALFAS", "long_name", "Orientation ksi-axis w.r.t. pos.x-axis at water level point");
  nc_.put_att("ALFAS", "units", "arc_degrees");
  nc_.define_var("KCS", NC_INT, {"N", "M"});
  nc_.put_att("KCS", "long_name", "Non-active/active water-level point");
  nc_.put_att("KCS", "comment", "0 = inactive (land or outside), 1 = active water, 2 = open boundary");
  nc_.define_var("DPS0", NC_FLOAT, {"N", "M"});
  nc_.put_att("DPS0", "long_name", "Initial bottom depth at zeta points (positive down)");
  nc_.put_att("DPS0", "units", "m");
  nc_.define_var("S1", NC_FLOAT, {"time", "N", "M"}, true);
  nc_.put_att("S1", "long_name", "Water-level in zeta point");
  nc_.put_att("S1", "units", "m");
  for (const char* v : {"U1", "V1"}) {
    nc_.define_var(v, NC_FLOAT, {"time", "KMAXOUT_RESTR", "N", "M"}, true);
    nc_.put_att(v, "long_name", std::string(v[0] == 'U' ? "U" : "V") + "-velocity per layer in " +
                                    (v[0] == 'U' ? "U" : "V") + "-point (synthetic)");
    nc_.put_att(v, "units", "m/s");
  }
  if (layers.layers > 1) {
    nc_.define_var("THICK", NC_FLOAT, {"KMAXOUT_RESTR"});
    nc_.put_att("THICK", "long_name", "Fraction part of layer thickness of total water-height");
    nc_.put_att("THICK", "units", "[ .01*% ]");
  }
  for (const char* v : {"KFU", "KFV"}) {
    nc_.define_var(v, NC_INT, {"time", "N", "M"}, true);
    nc_.put_att(v, "long_name", std::string("Non-active/active in ") + (v[2] == 'U' ? "U" : "V") + "-point");
  }
  for (const auto& [k, v] : attributes) nc_.put_att("", k, v);
  nc_.end_definitions();
  nc_.write("XZ", g.xz.data());
  nc_.write("YZ", g.yz.data());
  nc_.write("XCOR", g.xcor.data());
  nc_.write("YCOR", g.ycor.data());
  std::vector<float> f(g.alfas_deg.begin(), g.alfas_deg.end());
  nc_.write("ALFAS", f.data());
  nc_.write("KCS", g.kcs.data());
  f.assign(g.dps0_m.begin(), g.dps0_m.end());
  nc_.write("DPS0", f.data());
  if (layers.layers > 1) {
    const std::vector<double> t = layers.thickness();
    const std::vector<float> thick(t.begin(), t.end());
    nc_.write("THICK", thick.data());
  }
  active_ = g.kcs;
}

void Delft3DMapWriter::write_step(std::size_t k, UtcSeconds t, double level_m, const StaggeredFlow& flow) {
  const std::size_t cells = std::size_t(m_) * n_;
  const std::size_t start1[1] = {k}, one[1] = {1};
  const double seconds = t - epoch_;
  nc_.check(nc_put_vara_double(nc_.id(), nc_.var("time"), start1, one, &seconds), "writing 'time'");
  std::vector<float> level(cells, static_cast<float>(level_m));
  nc_.write_slab("S1", {k, 0, 0}, {1, std::size_t(n_), std::size_t(m_)}, level.data());
  if (layers_.layers == 1) {
    nc_.write_slab("U1", {k, 0, 0, 0}, {1, 1, std::size_t(n_), std::size_t(m_)}, flow.u_mps.data());
    nc_.write_slab("V1", {k, 0, 0, 0}, {1, 1, std::size_t(n_), std::size_t(m_)}, flow.v_mps.data());
  } else {
    std::vector<float> u, v;
    for (int l = 0; l < layers_.layers; ++l) {
      layers_.layer_currents(flow, l, u, v);
      nc_.write_slab("U1", {k, std::size_t(l), 0, 0}, {1, 1, std::size_t(n_), std::size_t(m_)}, u.data());
      nc_.write_slab("V1", {k, std::size_t(l), 0, 0}, {1, 1, std::size_t(n_), std::size_t(m_)}, v.data());
    }
  }
  const std::size_t start[3] = {k, 0, 0}, count[3] = {1, std::size_t(n_), std::size_t(m_)};
  nc_.check(nc_put_vara_int(nc_.id(), nc_.var("KFU"), start, count, flow.u_wet.data()), "writing 'KFU'");
  nc_.check(nc_put_vara_int(nc_.id(), nc_.var("KFV"), start, count, flow.v_wet.data()), "writing 'KFV'");
}

void Delft3DMapWriter::commit() {
  nc_.close();
  output_.commit();
}

}  // namespace tideplan
