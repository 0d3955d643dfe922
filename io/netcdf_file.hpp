#pragma once
// A thin RAII wrapper over netCDF-C: every failure becomes an exception naming the file and
// the variable or attribute involved. Missing or malformed inputs are InputError (exit 2).
#include <netcdf.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tideplan {

class NcFile {
 public:
  static NcFile open(const std::filesystem::path& path);    // read-only
  static NcFile create(const std::filesystem::path& path);  // netCDF-4, overwrites
  NcFile(NcFile&& o) noexcept;
  NcFile& operator=(NcFile&&) = delete;
  ~NcFile();

  const std::filesystem::path& path() const { return path_; }
  int id() const { return id_; }
  // Throws (InputError when `input`) "file: what: netCDF message" if status is an error.
  void check(int status, const std::string& what, bool input = false) const;
  [[noreturn]] void fail(const std::string& what) const;  // InputError "file: what"

  bool has_dim(const std::string& name) const;
  std::size_t dim_length(const std::string& name) const;
  bool has_var(const std::string& name) const;
  int var(const std::string& name) const;  // InputError when missing
  std::vector<std::string> var_dims(const std::string& name) const;
  std::vector<std::size_t> var_shape(const std::string& name) const;
  std::vector<std::string> var_names() const;
  std::optional<std::string> text_att(const std::string& var, const std::string& att) const;  // var "" = global
  std::optional<double> number_att(const std::string& var, const std::string& att) const;
  std::vector<double> numbers_att(const std::string& var, const std::string& att) const;

  // Whole variables, converted by netCDF to the requested type (no CF unpacking).
  std::vector<double> read_doubles(const std::string& name) const;
  std::vector<float> read_floats(const std::string& name) const;
  std::vector<std::uint8_t> read_bytes(const std::string& name) const;
  // A hyperslab: start/count per dimension.
  std::vector<float> read_floats(const std::string& name, const std::vector<std::size_t>& start,
                                 const std::vector<std::size_t>& count) const;

  // Writing (define mode until end_definitions()).
  int define_dim(const std::string& name, std::size_t length);
  // Large variables are deflated (level 1, shuffle) and chunked by layer.
  int define_var(const std::string& name, nc_type type, const std::vector<std::string>& dims,
                 bool compress = false);
  void put_att(const std::string& var, const std::string& att, const std::string& value);
  void put_att(const std::string& var, const std::string& att, double value);
  void put_att(const std::string& var, const std::string& att, const std::vector<double>& values);
  void put_att_int(const std::string& var, const std::string& att, const std::vector<int>& values);
  void put_att_byte(const std::string& var, const std::string& att, const std::vector<signed char>& values);
  // An attribute of the variable's own type (CF: _FillValue, flag_values, valid_max), converted from doubles.
  void put_att_typed(const std::string& var, const std::string& att, nc_type type, const std::vector<double>& values);
  void end_definitions();
  void write(const std::string& var, const double* data);
  void write(const std::string& var, const float* data);
  void write(const std::string& var, const std::uint8_t* data);
  void write(const std::string& var, const int* data);
  void write_slab(const std::string& var, const std::vector<std::size_t>& start,
                  const std::vector<std::size_t>& count, const float* data);
  void close();

 private:
  NcFile(std::filesystem::path p, int id) : path_(std::move(p)), id_(id) {}
  int var_or_global(const std::string& var) const;
  std::filesystem::path path_;
  int id_ = -1;
  bool reading_ = false;  // opened by open(): listed in io/open_inputs.hpp while open
};

}  // namespace tideplan
