// An ensemble in one CF file (docs/ensembles.md): a leading `realization` dimension read one
// member at a time, each equal to the fixture's current times its scale; and through the stage
// chain, member 1 (realization 0) is the central run bit for bit while the others differ.
#include <catch2/catch.hpp>

#include <cstring>

#include "core/errors.hpp"
#include "io/artefacts/ensemble_artefact.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "io/scenario/scenario.hpp"
#include "io/stages/ensemble_members.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/model_fixtures.hpp"
#include "tests/support/scenario_text.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

const std::vector<double> kScales{1.0, 0.5, 1.5};

struct Ensemble {
  std::filesystem::path dir, yaml;
  ModelFixture f;
};

Ensemble realization_file(const std::string& name, const std::string& ensemble) {
  Ensemble e;
  e.dir = temp_dir(name);
  e.f.times_s = every_10min(4);
  CfOptions o;
  o.realization_scales = kScales;
  write_cf((e.dir / "ensemble.nc").string(), e.f, o);
  ScenarioText st = scenario_around_middle(e.f, (e.dir / "ensemble.nc").string(), "cf", (e.dir / "out").string());
  st.window_extra = "  arrival_margin: 1h\n";
  st.extra = ensemble;
  e.yaml = e.dir / "s.yaml";
  write_text(e.yaml, st.yaml());
  return e;
}

}  // namespace

TEST_CASE("CF: a realization dimension, one member read at a time", "[ensemble]") {
  const Ensemble e = realization_file("cf-realizations", "ensemble:\n  members: 3\n  realizations: true\n");
  const Scenario s = load_scenario(e.yaml);
  REQUIRE(s.ensemble.count() == 3);
  const UtcSeconds from = kFixtureEpoch + 3600, to = kFixtureEpoch + 3 * 3600;
  for (std::size_t k = 0; k < kScales.size(); ++k) {
    const ModelForecast m = read_forecast_span(s, s.forecast.path, from, to, 0, "test", k);
    INFO("realization " << k);
    REQUIRE(m.times.size() == 13);
    REQUIRE(centre_current_error(e.f, m, kScales[k]) < 1e-5);
  }
  REQUIRE_THROWS_WITH(read_forecast_span(s, s.forecast.path, from, to, 0, "test", 3),
                      Catch::Contains("has 3 realizations along 'realization'"));
}

TEST_CASE("the stage chain on a realization file: member 1 is the central run, the others differ", "[ensemble]") {
  const Ensemble e = realization_file("chain-realizations", "ensemble:\n  members: 3\n  realizations: true\n");
  for (const char* stage : {"tideplan-ingest", "tideplan-regrid", "tideplan-solve", "tideplan-ensemble", "tideplan-derive"}) {
    const StageRun r = run_stage_exe(stage, "--scenario " + e.yaml.string());
    INFO(stage << ": " << r.output);
    REQUIRE(r.status == 0);
  }
  const auto out = e.dir / "out";
  const std::vector<float> central = read_values(out / "value.nc").by_speed.front().seconds;
  std::vector<std::vector<float>> members;
  for (const char* m : {"01", "02", "03"}) members.push_back(read_values(out / "members" / m / "value.nc").by_speed.front().seconds);
  REQUIRE(members[0].size() == central.size());
  CHECK(std::memcmp(members[0].data(), central.data(), central.size() * sizeof(float)) == 0);
  CHECK(std::memcmp(members[1].data(), central.data(), central.size() * sizeof(float)) != 0);
  CHECK(std::memcmp(members[2].data(), central.data(), central.size() * sizeof(float)) != 0);
  CHECK(read_ensemble(out / "ensemble.nc").members == 3);
  // More members than the file has realizations: exit 2, one line naming the count.
  write_text(e.yaml, read_text(e.yaml).replace(read_text(e.yaml).find("members: 3"), 10, "members: 4"));
  const StageRun r = run_stage_exe("tideplan-ensemble", "--scenario " + e.yaml.string());
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("member 04") && Catch::Contains("has 3 realizations"));
}

TEST_CASE("ensemble.realizations needs a CF forecast and a member count", "[ensemble]") {
  const Ensemble e = realization_file("realizations-refused", "ensemble:\n  realizations: true\n");
  REQUIRE_THROWS_WITH(load_scenario(e.yaml), Catch::Contains("key 'ensemble.members'"));
}
