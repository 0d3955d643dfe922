// Stage: the ensemble's members (docs/ensembles.md), each through ingest -> regrid -> solve on
// the central run's departure window, into members/NN/{flow.nc,value.nc}. Under `mpirun -np N`
// the members are dealt over the ranks (member k to rank (k - 1) mod N); without mpirun it is
// one rank. A member's result does not depend on the rank that made it, so the files are the
// same whatever N. A member that fails fails the stage, naming the member, and no member's
// files are published: each rank writes into members/NN.partial and renames only when every
// rank reported success.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <set>

#include "core/errors.hpp"
#include "core/solver/value_solver.hpp"
#include "io/artefacts/artefact_names.hpp"
#include "io/artefacts/flow_artefact.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "io/log.hpp"
#include "io/netcdf_file.hpp"
#include "io/readers/forecast_files.hpp"
#include "io/scenario/scenario_window.hpp"
#include "io/stages/ensemble_members.hpp"
#include "io/stages/regrid_stage.hpp"
#include "io/stages/target_in_water.hpp"
#include "pipeline/stage/stage_main.hpp"

using namespace tideplan;
namespace fs = std::filesystem;
namespace names = tideplan::artefacts;

namespace {

// What each member reports to every rank: a status and its error text.
constexpr std::size_t kMessageChars = 600;
enum MemberStatus : int { kMemberOk = 0, kMemberFailed = 1, kMemberBadInput = 2 };

class MpiSession {
 public:
  MpiSession() {
    MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiSession() { MPI_Finalize(); }
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

std::string perturbation_text(const ForecastPerturbation& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "phase %+.1f min, amplitude %+.1f %%, drift (%+.3f, %+.3f) m/s", p.phase_s / 60,
                100 * p.amplitude, p.drift_east_mps, p.drift_north_mps);
  return buf;
}

// One member through regrid and solve, into `folder` (created here).
void run_member(const Scenario& s, int member, const ModelForecast& forecast, const DepartureWindow& window,
                const fs::path& folder) {
  // A member's regrid and solve say what the central run's said: one line per member instead.
  const LogLevel level = Log::level();
  Log::set_level(std::max(level, LogLevel::warn));
  struct Restore {
    LogLevel level;
    ~Restore() { Log::set_level(level); }
  } restore{level};
  const FlowField flow = regrid_forecast(s, forecast);
  if (flow.times.front() > window.start || flow.times.back() < window.horizon_end)
    throw InputError(member_source(s, member) + ": member " + member_label(member, s.ensemble.count()) +
                     " covers " + format_iso8601(flow.times.front()) + " to " + format_iso8601(flow.times.back()) +
                     " (expected the central run's window " + format_iso8601(window.start) + " to " +
                     format_iso8601(window.horizon_end) + ")");
  ValueArtefact out;
  out.target = target_in_water(s, flow);
  out.crs_wkt = flow.crs_wkt;
  out.settings = s.solver;
  for (double speed : s.speeds())
    out.by_speed.push_back(solve_value_function(flow, out.target, speed, window, s.solver));
  fs::create_directories(folder);
  write_flow(folder / names::kFlow, flow, {"tideplan-ensemble", s.name, ""}, window.start);
  write_values(folder / names::kValue, out, {"tideplan-ensemble", s.name, ""});
}

void run(const StageContext& ctx) {
  const Scenario& s = ctx.scenario;
  if (!s.ensemble.enabled()) return;
  MpiSession mpi;
  if (mpi.rank() > 0) Log::set_stage("ensemble rank " + std::to_string(mpi.rank()));
  const int count = static_cast<int>(s.ensemble.count());
  // The central run's window: every member is solved on the same departures.
  const fs::path central_flow = s.artefact(names::kFlow);
  const FlowHeader header = read_flow_header(central_flow);
  const DepartureWindow window = [&] {
    const FlowField flow = read_flow(central_flow);
    return resolve_window(s, flow.times, read_flow_window_start(central_flow), central_flow.string());
  }();
  // A rank holds a member's model forecast (and, for generated members, the central one it is
  // drawn from), sized here by the central run's forecast.nc, besides the member's solve.
  double model_bytes = 0;
  if (fs::exists(s.artefact(names::kForecast))) {
    const NcFile forecast = NcFile::open(s.artefact(names::kForecast));
    model_bytes = double(forecast.dim_length("time")) * double(forecast.dim_length("row")) *
                  double(forecast.dim_length("col")) * ModelState::kBytesPerValue * (s.ensemble.generated() ? 2 : 1);
  }
  s.check_memory(model_bytes + solver_memory_bytes(header.grid, header.times,
                                                       (window.count + window.en_route_times().size()) * s.speeds().size(), 1),
                 central_flow.string() + ": a member's model forecast and grid " + std::to_string(header.grid.nx) +
                     " x " + std::to_string(header.grid.ny) + " x " + std::to_string(header.times) + " times",
                 "use a coarser area.resolution_m or a shorter window");
  if (mpi.rank() == 0)
    Log::info(std::to_string(count) + " members on " + std::to_string(mpi.size()) + " MPI rank(s), window " +
              format_iso8601(window.start) + " to " + format_iso8601(window.horizon_end));

  std::vector<int> status(count, kMemberOk);
  std::vector<unsigned char> messages(count * kMessageChars, 0);
  const auto fail = [&](int member, MemberStatus why, const std::string& text) {
    status[member - 1] = why;
    const std::string line = "member " + member_label(member, count) + ": " + text;
    std::memcpy(&messages[(member - 1) * kMessageChars], line.data(), std::min(line.size(), kMessageChars - 1));
  };
  std::optional<ModelForecast> central;  // read once per rank, with room for the phase errors
  for (int member = 1 + mpi.rank(); member <= count; member += mpi.size()) {
    const auto started = std::chrono::steady_clock::now();
    const fs::path partial = s.work_dir / names::kMembers / (member_label(member, count) + ".partial");
    try {
      fs::remove_all(partial);
      std::string what;
      if (s.ensemble.generated()) {
        if (!central)
          central = read_forecast_span(s, s.forecast.path, window.start, window.horizon_end,
                                       kPerturbationCutSd * s.ensemble.phase_sd_s, "the central run's window");
        const ForecastPerturbation p = draw_member(s.ensemble, member);
        what = perturbation_text(p);
        run_member(s, member, perturbed_forecast(*central, p, window.start, window.horizon_end), window, partial);
      } else if (s.ensemble.realizations) {
        what = "realization " + std::to_string(member - 1) + " of " + s.forecast.path;
        run_member(s, member,
                   read_forecast_span(s, s.forecast.path, window.start, window.horizon_end, 0, "the central run's window",
                                      member - 1),
                   window, partial);
      } else {
        what = member_source(s, member);
        run_member(s, member,
                   read_forecast_span(s, member_source(s, member), window.start, window.horizon_end, 0,
                                      "ensemble.files[" + std::to_string(member - 1) + "]"),
                   window, partial);
      }
      const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      char secs[32];
      std::snprintf(secs, sizeof secs, "%.1f s", took);
      Log::info("member " + member_label(member, count) + " (" + what + "): solved in " + secs);
    } catch (const InputError& e) {
      fail(member, kMemberBadInput, e.what());
    } catch (const std::exception& e) {
      fail(member, kMemberFailed, std::string("failed: ") + e.what());
    }
  }
  // Every rank learns every member's outcome: the owner's entries are the only nonzero ones
  // (bytes as unsigned, which MPI's MAX is defined on, so that no UTF-8 byte turns negative).
  MPI_Allreduce(MPI_IN_PLACE, status.data(), count, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, messages.data(), static_cast<int>(messages.size()), MPI_UNSIGNED_CHAR, MPI_MAX,
                MPI_COMM_WORLD);
  const auto failed = std::find_if(status.begin(), status.end(), [](int v) { return v != kMemberOk; });
  // This rank's members put in place, or cleared away. A file-system error here is said by
  // the rank that met it and then counted by all, so that no rank waits for one that has gone.
  int placing_failed = 0;
  try {
    for (int member = 1 + mpi.rank(); member <= count; member += mpi.size()) {
      const fs::path partial = s.work_dir / names::kMembers / (member_label(member, count) + ".partial");
      if (failed != status.end()) {
        fs::remove_all(partial);
        continue;
      }
      const fs::path folder = member_folder(s, member);
      fs::remove_all(folder);
      fs::rename(partial, folder);
    }
  } catch (const std::exception& e) {
    Log::error(std::string("cannot put the members in place: ") + e.what());
    placing_failed = 1;
  }
  MPI_Allreduce(MPI_IN_PLACE, &placing_failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  // One line from rank 0, which also carries the stage's exit status; the others end quietly
  // with 0. (Had they ended with the failure's status, mpirun would abort the job at the first
  // of them, and could kill rank 0 before it had said why: seen once in 2 runs under load.)
  // Rank 0 alone goes on to record the stage's inputs (the same file for every rank, on a file
  // system the nodes share, where two ranks' temporaries could share a PID).
  const auto end_quietly = [&] {
    MPI_Finalize();
    std::fflush(nullptr);
    std::_Exit(kExitOk);
  };
  if (mpi.rank() > 0) end_quietly();
  if (failed == status.end() && !placing_failed) {
    // Members of an earlier, larger ensemble (the staging folder starts as the last set) go.
    std::set<fs::path> wanted;
    for (int member = 1; member <= count; ++member) wanted.insert(member_folder(s, member));
    for (const auto& entry : fs::directory_iterator(s.work_dir / names::kMembers))
      if (!wanted.count(entry.path())) fs::remove_all(entry.path());
    Log::info("wrote " + std::to_string(count) + " members under " + (s.work_dir / names::kMembers).string());
    return;
  }
  if (failed == status.end()) {
    throw std::runtime_error("the members could not all be put in place under " +
                             (s.work_dir / names::kMembers).string() + " (the ranks' errors above)");
  }
  const int first = static_cast<int>(failed - status.begin());
  int failures = 0, bad_input = 0;
  for (int v : status) failures += v != kMemberOk, bad_input += v == kMemberBadInput;
  const std::string text = std::string(reinterpret_cast<const char*>(&messages[first * kMessageChars])) +
                           (failures > 1 ? " (and " + std::to_string(failures - 1) + " more members)" : "") +
                           "; no member published";
  if (bad_input == failures) throw InputError(text);
  throw std::runtime_error(text);
}

StageFiles files(const Scenario& s) {
  if (!s.ensemble.enabled()) return {};
  StageFiles io{{s.artefact(names::kFlow)}, {}};
  if (s.ensemble.files.empty()) {
    for (const auto& f : expand_forecast_path(s.forecast.path)) io.inputs.push_back(f);
  } else {
    for (const auto& pattern : s.ensemble.files)
      for (const auto& f : expand_forecast_path(pattern)) io.inputs.push_back(f);
  }
  for (int member = 1; member <= static_cast<int>(s.ensemble.count()); ++member) {
    io.outputs.push_back(member_folder(s, member) / names::kFlow);
    io.outputs.push_back(member_folder(s, member) / names::kValue);
  }
  return io;
}

}  // namespace

int main(int argc, char** argv) {
  return run_stage(argc, argv, {"tideplan-ensemble",
                                "The ensemble's members through regrid and solve (members/NN/value.nc), over MPI ranks",
                                nullptr, run, files});
}
