#include "io/netcdf_file.hpp"

#include <stdexcept>

#include "core/errors.hpp"
#include "io/open_inputs.hpp"

namespace fs = std::filesystem;

namespace tideplan {

NcFile NcFile::open(const fs::path& path) {
  if (!fs::exists(path)) throw InputError(path.string() + ": file not found");
  int id = -1;
  note_input_opened(path);  // before nc_open: a corrupted file can hang it already
  const int st = nc_open(path.c_str(), NC_NOWRITE, &id);
  if (st != NC_NOERR) {
    note_input_closed(path);
    throw InputError(path.string() + ": not a readable NetCDF file (" + nc_strerror(st) + ")");
  }
  NcFile f(path, id);
  f.reading_ = true;
  return f;
}

NcFile NcFile::create(const fs::path& path) {
  int id = -1;
  const int st = nc_create(path.c_str(), NC_NETCDF4 | NC_CLOBBER, &id);
  if (st != NC_NOERR)
    throw std::runtime_error(path.string() + ": cannot create NetCDF file (" + nc_strerror(st) + ")");
  return NcFile(path, id);
}

NcFile::NcFile(NcFile&& o) noexcept : path_(std::move(o.path_)), id_(o.id_), reading_(o.reading_) {
  o.id_ = -1;
  o.reading_ = false;
}

NcFile::~NcFile() {
  if (id_ >= 0) nc_close(id_);
  if (reading_) note_input_closed(path_);
}

void NcFile::close() {
  if (id_ >= 0) {
    const int st = nc_close(id_);
    id_ = -1;
    if (reading_) note_input_closed(path_);
    reading_ = false;
    check(st, "closing");
  }
}

void NcFile::check(int status, const std::string& what, bool input) const {
  if (status == NC_NOERR) return;
  const std::string msg = path_.string() + ": " + what + ": " + nc_strerror(status);
  if (input) throw InputError(msg);
  throw std::runtime_error(msg);
}

void NcFile::fail(const std::string& what) const { throw InputError(path_.string() + ": " + what); }

bool NcFile::has_dim(const std::string& name) const {
  int d;
  return nc_inq_dimid(id_, name.c_str(), &d) == NC_NOERR;
}

std::size_t NcFile::dim_length(const std::string& name) const {
  int d;
  if (nc_inq_dimid(id_, name.c_str(), &d) != NC_NOERR) fail("missing dimension '" + name + "'");
  std::size_t len;
  check(nc_inq_dimlen(id_, d, &len), "dimension '" + name + "'", true);
  return len;
}

bool NcFile::has_var(const std::string& name) const {
  int v;
  return nc_inq_varid(id_, name.c_str(), &v) == NC_NOERR;
}

int NcFile::var(const std::string& name) const {
  int v;
  if (nc_inq_varid(id_, name.c_str(), &v) != NC_NOERR) fail("missing variable '" + name + "'");
  return v;
}

int NcFile::var_or_global(const std::string& name) const { return name.empty() ? NC_GLOBAL : var(name); }

std::vector<std::string> NcFile::var_dims(const std::string& name) const {
  const int v = var(name);
  int nd;
  check(nc_inq_varndims(id_, v, &nd), "variable '" + name + "'", true);
  std::vector<int> ids(nd);
  check(nc_inq_vardimid(id_, v, ids.data()), "variable '" + name + "'", true);
  std::vector<std::string> out;
  for (int d : ids) {
    char buf[NC_MAX_NAME + 1];
    check(nc_inq_dimname(id_, d, buf), "dimension of '" + name + "'", true);
    out.emplace_back(buf);
  }
  return out;
}

std::vector<std::size_t> NcFile::var_shape(const std::string& name) const {
  std::vector<std::size_t> out;
  for (const auto& d : var_dims(name)) out.push_back(dim_length(d));
  return out;
}

std::vector<std::string> NcFile::var_names() const {
  int n;
  check(nc_inq_nvars(id_, &n), "listing variables", true);
  std::vector<std::string> out;
  for (int v = 0; v < n; ++v) {
    char buf[NC_MAX_NAME + 1];
    check(nc_inq_varname(id_, v, buf), "variable name", true);
    out.emplace_back(buf);
  }
  return out;
}

std::optional<std::string> NcFile::text_att(const std::string& var, const std::string& att) const {
  const int v = var_or_global(var);
  nc_type type;
  std::size_t len;
  if (nc_inq_att(id_, v, att.c_str(), &type, &len) != NC_NOERR) return std::nullopt;
  if (type == NC_CHAR) {
    std::string s(len, '\0');
    check(nc_get_att_text(id_, v, att.c_str(), s.data()), "attribute '" + att + "'", true);
    while (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }
  if (type == NC_STRING && len == 1) {
    char* p = nullptr;
    check(nc_get_att_string(id_, v, att.c_str(), &p), "attribute '" + att + "'", true);
    std::string s = p ? p : "";
    nc_free_string(1, &p);
    return s;
  }
  return std::nullopt;
}

std::vector<double> NcFile::numbers_att(const std::string& var, const std::string& att) const {
  const int v = var_or_global(var);
  nc_type type;
  std::size_t len;
  if (nc_inq_att(id_, v, att.c_str(), &type, &len) != NC_NOERR) return {};
  if (type == NC_CHAR || type == NC_STRING) return {};
  std::vector<double> out(len);
  check(nc_get_att_double(id_, v, att.c_str(), out.data()), "attribute '" + att + "'", true);
  return out;
}

std::optional<double> NcFile::number_att(const std::string& var, const std::string& att) const {
  const auto v = numbers_att(var, att);
  if (v.empty()) return std::nullopt;
  return v.front();
}

std::vector<double> NcFile::read_doubles(const std::string& name) const {
  std::size_t n = 1;
  for (auto s : var_shape(name)) n *= s;
  std::vector<double> out(n);
  check(nc_get_var_double(id_, var(name), out.data()), "reading '" + name + "'", true);
  return out;
}

std::vector<float> NcFile::read_floats(const std::string& name) const {
  std::size_t n = 1;
  for (auto s : var_shape(name)) n *= s;
  std::vector<float> out(n);
  check(nc_get_var_float(id_, var(name), out.data()), "reading '" + name + "'", true);
  return out;
}

std::vector<std::uint8_t> NcFile::read_bytes(const std::string& name) const {
  std::size_t n = 1;
  for (auto s : var_shape(name)) n *= s;
  std::vector<std::uint8_t> out(n);
  check(nc_get_var_uchar(id_, var(name), out.data()), "reading '" + name + "'", true);
  return out;
}

std::vector<float> NcFile::read_floats(const std::string& name, const std::vector<std::size_t>& start,
                                       const std::vector<std::size_t>& count) const {
  std::size_t n = 1;
  for (auto c : count) n *= c;
  std::vector<float> out(n);
  check(nc_get_vara_float(id_, var(name), start.data(), count.data(), out.data()),
        "reading '" + name + "'", true);
  return out;
}

int NcFile::define_dim(const std::string& name, std::size_t length) {
  int d;
  check(nc_def_dim(id_, name.c_str(), length, &d), "defining dimension '" + name + "'");
  return d;
}

int NcFile::define_var(const std::string& name, nc_type type, const std::vector<std::string>& dims,
                       bool compress) {
  std::vector<int> ids;
  for (const auto& d : dims) {
    int id;
    check(nc_inq_dimid(id_, d.c_str(), &id), "dimension '" + d + "'");
    ids.push_back(id);
  }
  int v;
  check(nc_def_var(id_, name.c_str(), type, static_cast<int>(ids.size()), ids.data(), &v),
        "defining variable '" + name + "'");
  if (compress && dims.size() >= 2) {
    std::vector<std::size_t> chunks;
    for (std::size_t k = 0; k < dims.size(); ++k)
      chunks.push_back(k + 2 < dims.size() ? 1 : dim_length(dims[k]));
    check(nc_def_var_chunking(id_, v, NC_CHUNKED, chunks.data()), "chunking '" + name + "'");
    check(nc_def_var_deflate(id_, v, 1, 1, 1), "compressing '" + name + "'");
  }
  return v;
}

void NcFile::put_att(const std::string& var, const std::string& att, const std::string& value) {
  check(nc_put_att_text(id_, var_or_global(var), att.c_str(), value.size(), value.c_str()),
        "attribute '" + att + "'");
}

void NcFile::put_att(const std::string& var, const std::string& att, double value) {
  put_att(var, att, std::vector<double>{value});
}

void NcFile::put_att(const std::string& var, const std::string& att, const std::vector<double>& values) {
  check(nc_put_att_double(id_, var_or_global(var), att.c_str(), NC_DOUBLE, values.size(), values.data()),
        "attribute '" + att + "'");
}

void NcFile::put_att_int(const std::string& var, const std::string& att, const std::vector<int>& values) {
  check(nc_put_att_int(id_, var_or_global(var), att.c_str(), NC_INT, values.size(), values.data()),
        "attribute '" + att + "'");
}

void NcFile::put_att_byte(const std::string& var, const std::string& att,
                          const std::vector<signed char>& values) {
  check(nc_put_att_schar(id_, var_or_global(var), att.c_str(), NC_BYTE, values.size(), values.data()),
        "attribute '" + att + "'");
}

void NcFile::put_att_typed(const std::string& var, const std::string& att, nc_type type,
                           const std::vector<double>& values) {
  check(nc_put_att_double(id_, var_or_global(var), att.c_str(), type, values.size(), values.data()),
        "attribute '" + att + "'");
}

void NcFile::end_definitions() { check(nc_enddef(id_), "leaving define mode"); }

void NcFile::write(const std::string& v, const double* d) { check(nc_put_var_double(id_, var(v), d), "writing '" + v + "'"); }
void NcFile::write(const std::string& v, const float* d) { check(nc_put_var_float(id_, var(v), d), "writing '" + v + "'"); }
void NcFile::write(const std::string& v, const std::uint8_t* d) { check(nc_put_var_uchar(id_, var(v), d), "writing '" + v + "'"); }
void NcFile::write(const std::string& v, const int* d) { check(nc_put_var_int(id_, var(v), d), "writing '" + v + "'"); }

void NcFile::write_slab(const std::string& v, const std::vector<std::size_t>& start,
                        const std::vector<std::size_t>& count, const float* d) {
  check(nc_put_vara_float(id_, var(v), start.data(), count.data(), d), "writing '" + v + "'");
}

}  // namespace tideplan
