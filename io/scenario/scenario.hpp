#pragma once
// The scenario: what operators describe in YAML (operational area, forecast, vehicle, target,
// departure window, solver, planners), validated in full when a stage starts so that a
// typo fails in a second rather than after the solve.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "core/products/ensemble_products.hpp"
#include "core/running_cost.hpp"
#include "core/travel_depths.hpp"
#include "core/solver/solver_settings.hpp"
#include "io/scenario/scenario_file.hpp"

namespace tideplan {

struct GeoPoint {
  double lon_deg = 0, lat_deg = 0;
};

// A place given either in lon/lat (WGS 84) or in metres of the scenario CRS.
struct Place {
  std::optional<GeoPoint> geo;
  std::optional<double> x_m, y_m;
  std::string key;  // where it came from, for messages ("target")
};

// Where tideplan-synth-forecast writes, under work_dir; forecast.path when that is left empty
// with forecast.synthetic.enabled (a --work-dir override then needs --forecast too).
inline constexpr const char* kSyntheticForecastFile = "synthetic/sado-map.nc";

struct ForecastSpec {
  std::string path;  // file or glob; may be replaced by --forecast or FORECAST
  std::string layout;
  std::map<std::string, std::string> variables;
  std::string current_layer;
  std::string crs;  // the CRS of the model's x/y when they are metres; "" = lon/lat degrees
  // Of a CF file with a realization dimension, the member read (0: the control, the central run).
  std::size_t realization = 0;
  struct Synthetic {
    bool enabled = false;
    UtcSeconds start = 0;
    double duration_s = 0, step_s = 600, resolution_m = 100;
    std::filesystem::path land_mask;  // GDAL raster, lon/lat, nonzero = land
    int layers = 1;                   // sigma layers (synthetic/vertical_structure.hpp)
    double exchange_speed_mps = 0.15;  // of the estuarine exchange flow in layered files
  } synthetic;
};

struct AreaSpec {
  std::string crs;  // "auto", "EPSG:n" or WKT
  double lon_min = 0, lon_max = 0, lat_min = 0, lat_max = 0;
  std::filesystem::path polygon;
  double resolution_m = 100;
};

struct ObstacleSpec {
  bool model_land = true, outside_model = true;
  std::filesystem::path land_polygons;
  std::vector<std::filesystem::path> exclusion_zones;
};

// Energy-optimal plans (vehicle.cost with energy: true, and vehicle.power; docs/energy.md):
// the vehicle chooses its speed from min_speed_mps to vehicle.speed_mps.
struct EnergySpec {
  PowerModel power;
  double time_weight_j_per_s = 0;  // 0: least energy
  double min_speed_mps = 0.3;
  int speeds = 8;
  std::optional<double> battery_wh;  // the budget the maps show
  // More time weights (J/s) for the time-energy trade-off of the energy plan's deployment: one
  // more solve each (docs/energy.md, "Pareto front").
  std::vector<double> pareto_time_weights;
};

// The travel depth as a decision (vehicle.depths_m with two or more depths; docs/depth.md): a
// current and obstacles per depth, the vehicle diving, climbing and holding a depth where it pays.
struct DepthSpec {
  TravelDepths travel;
  // A depth is an obstacle where the water column (with the water level) is shallower than it
  // plus this.
  double bottom_clearance_m = 1;
  // The water depth a vehicle at travel depth k needs.
  double min_water_m(std::size_t k) const { return travel.depths_m[k] + bottom_clearance_m; }
};

struct VehicleSpec {
  std::string name;
  double speed_mps = 1;
  double min_depth_m = 0;
  std::optional<EnergySpec> energy;
  std::optional<DepthSpec> depth;
  // The energy plans' running cost (energy must be set).
  RunningCost energy_cost() const { return energy_cost(energy->time_weight_j_per_s); }
  RunningCost energy_cost(double time_weight_j_per_s) const {
    return RunningCost::energy(energy->power, energy->min_speed_mps, speed_mps, energy->speeds, time_weight_j_per_s);
  }
};

struct TargetSpec {
  Place centre;
  double radius_m = 100;
};

struct WindowSpec {
  enum class Start { explicit_time, first_forecast_time, low_tide };
  Start start_kind = Start::first_forecast_time;
  UtcSeconds start = 0;           // explicit_time
  UtcSeconds low_tide_after = 0;  // low_tide
  std::optional<GeoPoint> tide_station;
  double duration_s = 12 * 3600.0, departure_step_s = 600, arrival_margin_s = 0;
};

struct DeploymentSpec {
  std::vector<std::pair<UtcSeconds, UtcSeconds>> allowed_departures;
  std::vector<UtcSeconds> isochrone_departures;
  double isochrone_step_s = 3600;
  std::filesystem::path candidate_area;
  MemberStatistic robust = MemberStatistic::mean;  // with an ensemble: what the robust t* minimises
};

struct RendezvousFollower {
  std::string name;
  double speed_mps = 1;
  bool free_departure = false;  // t_r map; otherwise leaves with the leader
  std::optional<Place> start;   // a chosen start for the rendezvous trajectories
};

struct RendezvousPlan {
  std::string name;
  Place leader_start;
  UtcSeconds leader_departure = 0;
  double leader_speed_mps = 1;
  double band_s = 900;
  std::vector<RendezvousFollower> followers;
};

// A multi-stage mission (docs/missions.md): from the launch through the survey sites in order
// to the recovery area, which is the scenario's target disc.
struct MissionSiteSpec {
  std::string name;
  Place centre;
  double radius_m = 100;
  double survey_s = 0;
  bool may_wait = false;  // may start the survey later than it arrives
  std::optional<std::pair<UtcSeconds, UtcSeconds>> arrive_between;
};

struct MissionSpec {
  std::vector<MissionSiteSpec> sites;
  std::optional<std::pair<UtcSeconds, UtcSeconds>> recovery_between;
  bool wait_for_recovery = true;  // an early arrival waits at the recovery area for its window
  bool compare_greedy = true;     // also plan each leg as early as possible, for the report
  std::optional<Place> launch;    // plan from here; none: the best cell of the candidate area
  bool enabled() const { return !sites.empty() || recovery_between.has_value(); }
};

// An ensemble of forecasts (docs/ensembles.md): members generated around the scenario's
// forecast with drawn tidal phase, amplitude and wind-drift errors, or one member per file.
struct EnsembleSpec {
  int members = 0;            // drawn around the forecast, or (with realizations) read from its realizations
  bool realizations = false;  // forecast.path is a CF file with a realization dimension: member k is realization k - 1
  std::uint64_t seed = 1;
  double phase_sd_s = 900, amplitude_sd = 0.15, drift_sd_mps = 0.05;
  std::vector<std::string> files;       // one member each, in forecast.layout
  std::optional<UtcSeconds> deadline;   // also the probability of arriving by it
  std::size_t count() const { return files.empty() ? static_cast<std::size_t>(members) : files.size(); }
  bool generated() const { return files.empty() && !realizations; }
  bool enabled() const { return count() > 0; }
};

struct ExportSpec {
  bool figures = true, report = true;
  // value_contours.png: V at the departure this long after the window start, with level
  // curves this far apart (the reference study's figure: 1 h 10 after low water, 1 h).
  double value_contours_after_s = 4200, value_contours_step_s = 3600;
};

struct Scenario {
  std::string name;
  std::filesystem::path file;      // the scenario YAML
  std::filesystem::path work_dir;  // artefacts
  ForecastSpec forecast;
  AreaSpec area;
  ObstacleSpec obstacles;
  VehicleSpec vehicle;
  TargetSpec target;
  WindowSpec window;
  SolverSettings solver;
  double max_memory_bytes = 0;
  DeploymentSpec deployment;
  std::vector<RendezvousPlan> rendezvous;
  MissionSpec mission;
  EnsembleSpec ensemble;
  ExportSpec exports;
  // run.stage_timeout: a stage still running after it is ended (pipeline/stage/stage_guard.hpp).
  double stage_timeout_s = 7200;
  std::string stage_timeout_text = "2h";

  // Distinct vehicle speeds, the main vehicle's first: one value function each.
  std::vector<double> speeds() const;
  // InputError "<what> needs 1.2 GiB, more than the 0.8 GiB allowed (solver.max_memory_gib);
  // <remedy>" when `need_bytes` exceeds the limit: every stage refuses before it allocates.
  void check_memory(double need_bytes, const std::string& what, const std::string& remedy) const;
  std::filesystem::path artefact(const std::string& file_name) const { return work_dir / file_name; }
};

// Range limits of scenario values beyond which a value is a typo, not a plan: solver.threads
// (a huge count overflows the stack of the OpenMP runtime), departures over the window,
inline constexpr int kMaxThreads = 1024;
inline constexpr int kMaxDepartures = 100000;
// Speeds (no AUV is faster), target radii, grid spacings (a synthetic model coarser than
// 1 km has no estuary left) and the least depth (the deepest ocean).
inline constexpr double kMaxSpeedMps = 50;
inline constexpr double kMaxRadiusM = 100e3;
inline constexpr double kMaxResolutionM = 100e3;
inline constexpr double kMaxSyntheticResolutionM = 1000;
inline constexpr double kMaxDepthM = 11000;

// "5m" -> 5; nullopt when not a depth in metres.
std::optional<double> parse_depth_m(const std::string& text);

// Loads and validates; throws InputError naming file, line and key on any problem.
Scenario load_scenario(const std::filesystem::path& scenario_file,
                       const std::filesystem::path& defaults_file = ScenarioFile::default_defaults_path());

}  // namespace tideplan
