// A mutation smoke run of the scenario fuzz target (fuzz/fuzz_scenario.cpp, compiled into this
// test) in every `make test`: each seed of fuzz/seeds/scenario mutated 1000 times by a seeded
// generator (byte changes, cut spans, YAML tokens inserted, lines repeated), the same inputs
// every run so that a failure reproduces. It has neither libFuzzer's coverage guidance nor the
// sanitizers (those are `make fuzz`, docs/fuzzing.md); it catches a crash, a hang (ctest's
// time limit) or an exception other than InputError escaping the loader.
#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "tests/support/fixtures.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fs = std::filesystem;
using namespace tideplan::test;

namespace {

// What breaks YAML and the loader's expectations: structure, anchors, tags, quotes, documents,
// numbers and dates out of range, bytes that are not UTF-8.
const std::vector<std::string> kTokens = {
    ":", "\n", " ", "- ", "[", "]", "{", "}", ",", "&a ", "*a", "!!str ", "!!binary ", "'", "\"", "#", "---\n",
    "...\n", "? ", "|\n", ">\n", "\t", "\xff", "\xc3", "1e400", "-1", "0", "nan", "null", "~", "true",
    "2018-02-31T00:00Z", "99999999h", "0.0000001", "<<: *a\n", "%YAML 1.2\n", "\\u0000", "\r\n"};

std::string mutated(const std::string& seed, std::mt19937_64& rng) {
  std::string s = seed;
  auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % (n ? n : 1)); };
  const int ops = 1 + static_cast<int>(pick(4));
  for (int k = 0; k < ops; ++k) {
    switch (pick(4)) {
      case 0:  // a byte changed
        if (!s.empty()) s[pick(s.size())] = static_cast<char>(rng() & 0xff);
        break;
      case 1: {  // a span cut
        if (s.empty()) break;
        const std::size_t at = pick(s.size());
        s.erase(at, 1 + pick(16));
        break;
      }
      case 2:  // a token inserted
        s.insert(pick(s.size() + 1), kTokens[pick(kTokens.size())]);
        break;
      default: {  // a line repeated elsewhere
        if (s.empty()) break;
        const std::size_t a = s.rfind('\n', pick(s.size()));
        const std::size_t from = a == std::string::npos ? 0 : a + 1;
        const std::size_t to = s.find('\n', from);
        const std::string line = s.substr(from, (to == std::string::npos ? s.size() : to + 1) - from);
        s.insert(pick(s.size() + 1), line);
      }
    }
  }
  return s;
}

}  // namespace

TEST_CASE("the scenario fuzz target survives 1000 seeded mutations of each seed") {
  const fs::path seeds = fs::path(TIDEPLAN_SOURCE_DIR) / "fuzz" / "seeds" / "scenario";
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(seeds)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 6);
  std::mt19937_64 rng(20261215);
  const fs::path failure = temp_dir("fuzz-smoke") / "failing-input.yaml";
  std::size_t runs = 0;
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::string seed{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    for (int k = 0; k < 1000; ++k) {
      const std::string input = mutated(seed, rng);
      // Kept before the run: a crash leaves it behind to reproduce with.
      write_text(failure, input);
      INFO("mutation " << k << " of " << f.filename() << ", input in " << failure);
      REQUIRE_NOTHROW(LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size()));
      ++runs;
    }
  }
  fs::remove(failure);
  CHECK(runs == 1000 * files.size());
}
