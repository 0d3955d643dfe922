#pragma once
// What the readers of every layout share: the open file, the layout's variable names with
// the scenario's overrides, the chosen current layer, the static grid and the times, and the
// accessors of the reader interface that follow from them.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/flow/water_column.hpp"
#include "io/readers/cf_variable.hpp"
#include "io/readers/forecast_reader.hpp"
#include "io/readers/model_file.hpp"
#include "io/netcdf_file.hpp"
#include "io/readers/variable_names.hpp"

namespace tideplan {

class ModelFileReader : public ForecastReader {
 public:
  const std::filesystem::path& path() const override { return file_.path(); }
  const ModelGrid& grid() const override { return grid_; }
  const std::vector<UtcSeconds>& times() const override { return times_; }
  bool synthetic() const override { return says_synthetic(file_); }

 protected:
  ModelFileReader(const std::filesystem::path& path, const std::string& layout,
                  std::map<std::string, std::string> default_names, const ForecastSpec& spec)
      : file_(NcFile::open(path)),
        names_(layout, std::move(default_names), spec.variables),
        layer_(parse_current_layer(spec.current_layer)) {}

  // The series of one cell of a (time, rows, cols) variable, at every time of the file.
  std::vector<float> cell_series(const std::string& variable, std::size_t cell) const {
    return read_cf_floats(file_, variable, {0, cell / grid_.cols, cell % grid_.cols}, {times_.size(), 1, 1});
  }

  NcFile file_;
  VariableNames names_;
  CurrentLayer layer_;
  ModelGrid grid_;
  std::vector<UtcSeconds> times_;
};

}  // namespace tideplan
