// The ensemble on MPI ranks, run as an operator runs it (scripts/run-scenario, MPI_RANKS=N),
// on sado-small with four generated members:
// - two ranks give the same robust products as one, bit for bit: the GeoTIFFs' pixels and
//   georeferencing (their metadata differ by creation time and scenario name, as any two
//   runs' do), ensemble.nc's statistics and every member's V;
// - a member that fails on rank 1 fails the run with exit status 2 and one line naming the
//   member, and nothing is published: the last good set stays, no member folder is left.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>

#include "io/artefacts/ensemble_artefact.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "tests/support/gdal_datasets.hpp"
#include "tests/support/hostile_paths.hpp"

using namespace tideplan;
namespace fs = std::filesystem;

namespace {

// sado-small with `ensemble` (YAML of the section) and its work folder at `work`; the
// scenario's data paths made absolute, since the file is written elsewhere.
fs::path ensemble_scenario(const fs::path& dir, const std::string& name, const fs::path& work,
                           const std::string& ensemble, bool report = false) {
  const std::string text = test::shipped_scenario_text("sado-small");
  const fs::path yaml = dir / (name + ".yaml");
  test::write_text(yaml, "name: " + name + "\nwork_dir: " + work.string() + "\n" + text +
                             "\nexport:\n  figures: " + (report ? "true" : "false") + "\n  report: " +
                             (report ? "true" : "false") + "\n" + ensemble);
  return yaml;
}

test::ProgramRun run_scenario(const fs::path& dir, const fs::path& yaml, int ranks) {
  return test::run_in(dir, {"BIN=" TIDEPLAN_BIN_DIR, "MPI_RANKS=" + std::to_string(ranks), test::kRunScenarioScript,
                            yaml.string()});
}

// A GeoTIFF's pixels as bytes, with its size, transform and CRS.
std::string raster_content(const fs::path& path) {
  const test::Dataset d = test::open_raster(path);
  GDALRasterBand* band = d->GetRasterBand(1);
  const int nx = d->GetRasterXSize(), ny = d->GetRasterYSize();
  const int bytes = GDALGetDataTypeSizeBytes(band->GetRasterDataType());
  std::string out(static_cast<std::size_t>(nx) * ny * bytes, '\0');
  REQUIRE(band->RasterIO(GF_Read, 0, 0, nx, ny, out.data(), nx, ny, band->GetRasterDataType(), 0, 0) == CE_None);
  double gt[6];
  d->GetGeoTransform(gt);
  out.append(reinterpret_cast<const char*>(gt), sizeof gt);
  return out + d->GetProjectionRef() + std::to_string(nx) + "x" + std::to_string(ny);
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

const std::string kMembers =
    "ensemble:\n  members: 4\n  seed: 11\n  phase_sd: 20min\n  deadline: \"2018-09-14T03:30Z\"\n";
const std::vector<std::string> kRobustRasters{"robust_deploy_time.tif", "robust_time_to_target.tif",
                                              "robust_arrive_probability.tif", "ensemble_mean.tif", "ensemble_spread.tif",
                                              "deadline_probability.tif", "central_plan_excess.tif",
                                              "central_plan_arrive_probability.tif"};

}  // namespace

TEST_CASE("an ensemble on two MPI ranks: the products of one rank, and a failing member publishes nothing",
          "[ensemble][mpi]") {
  const fs::path dir = test::temp_dir("ensemble-mpi");
  const fs::path one = dir / "one", two = dir / "two";
  const test::ProgramRun a = run_scenario(dir, ensemble_scenario(dir, "one", one, kMembers, true), 1);
  INFO(a.output);
  REQUIRE(a.status == 0);
  REQUIRE(a.output.find("4 members on 1 MPI rank(s)") != std::string::npos);
  const test::ProgramRun b = run_scenario(dir, ensemble_scenario(dir, "two", two, kMembers), 2);
  INFO(b.output);
  REQUIRE(b.status == 0);
  REQUIRE(b.output.find("4 members on 2 MPI rank(s)") != std::string::npos);
  // Members 2 and 4 came from rank 1, whose lines say so.
  REQUIRE(b.output.find("ensemble rank 1: member 02") != std::string::npos);
  REQUIRE(b.output.find("ensemble rank 1: member 04") != std::string::npos);
  for (const std::string& raster : kRobustRasters) {
    INFO(raster);
    REQUIRE(raster_content(one / raster) == raster_content(two / raster));
  }
  const EnsembleValueStatistics s1 = read_ensemble(one / "ensemble.nc"), s2 = read_ensemble(two / "ensemble.nc");
  REQUIRE(s1.members == 4);
  for (auto field : {&EnsembleValueStatistics::mean_s, &EnsembleValueStatistics::spread_s,
                     &EnsembleValueStatistics::p90_s, &EnsembleValueStatistics::worst_s,
                     &EnsembleValueStatistics::arrive_probability, &EnsembleValueStatistics::deadline_probability})
    REQUIRE(same_bits(s1.*field, s2.*field));
  for (const char* member : {"01", "02", "03", "04"}) {
    const ValueArtefact v1 = read_values(one / "members" / member / "value.nc");
    const ValueArtefact v2 = read_values(two / "members" / member / "value.nc");
    REQUIRE(same_bits(v1.by_speed.front().seconds, v2.by_speed.front().seconds));
  }
  // The members differ from each other and from the central forecast: a phase error of
  // 20 min moves V by minutes.
  const ValueArtefact central = read_values(one / "value.nc");
  const ValueArtefact m1 = read_values(one / "members/01/value.nc");
  REQUIRE_FALSE(same_bits(central.by_speed.front().seconds, m1.by_speed.front().seconds));

  // What the operator reads: the report's section with the arrival-time histogram, as Chromium
  // lays it out.
  const std::string html = test::read_text(one / "report.html");
  CHECK(html.find("<h2>Forecast uncertainty: 4 members</h2>") != std::string::npos);
  for (const char* png : {"ensemble_arrivals.png", "ensemble_fragility.png"})
    CHECK(html.find(std::string("alt='") + png + "'") != std::string::npos);
  const std::string check = "/usr/bin/python3 " TIDEPLAN_SOURCE_DIR "/tests/report/check_report.py " + one.string() + " 2>&1";
  INFO(check);
  CHECK(std::system(check.c_str()) == 0);

  // Members that do not fit in memory together: derive refuses before reading them.
  const fs::path tight = dir / "tight.yaml";
  test::write_text(tight, test::read_text(dir / "one.yaml") + "solver:\n  max_memory_gib: 0.001\n");
  const test::StageRun refused =
      test::run_stage_exe("tideplan-derive", "--scenario " + tight.string() + " --work-dir " + fs::canonical(one).string());
  INFO(refused.output);
  CHECK(refused.status == 2);
  CHECK_THAT(refused.output, Catch::Contains("holding the 4 members' flow.nc and value.nc at once needs"));

  // Member 2 (on rank 1 of 2) is not a forecast file; member 1 is the published forecast.
  fs::copy_file(one / "synthetic/sado-map.nc", dir / "good.nc");
  // A name with a non-ASCII byte: the message crosses ranks as bytes and must arrive whole.
  const fs::path bad = dir / "bad-Set\u00fabal.nc";
  test::write_text(bad, "not a NetCDF file\n");
  const std::string before = test::read_text(one / "run.json");
  const std::string published = fs::read_symlink(one).string();
  const test::ProgramRun c = run_scenario(
      dir,
      ensemble_scenario(dir, "one", one,
                        "ensemble:\n  files: [" + (dir / "good.nc").string() + ", " + bad.string() + "]\n"),
      2);
  INFO(c.output);
  REQUIRE(c.status == 2);
  REQUIRE(c.output.find("ERROR ensemble: member 02: " + bad.string()) != std::string::npos);
  REQUIRE(c.output.find("no member published") != std::string::npos);
  REQUIRE(c.output.find("failed in stage ensemble") != std::string::npos);
  REQUIRE(fs::read_symlink(one).string() == published);
  REQUIRE(test::read_text(one / "run.json") == before);
  for (const auto& e : fs::recursive_directory_iterator(dir / "one.runs")) {
    INFO(e.path());
    REQUIRE(e.path().string().find(".partial") == std::string::npos);
  }
}
