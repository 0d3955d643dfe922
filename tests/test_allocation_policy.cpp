// The allocation policy (pipeline/runtime/allocation_policy.cpp) is what every program links: large
// arrays start on a 2 MiB boundary, where the kernel can back them with huge pages, and
// small ones keep glibc's usual path.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

TEST_CASE("arrays of 8 MB and more start on a huge-page boundary, smaller ones are ordinary") {
  constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20;
  for (std::size_t mb : {8, 35, 100}) {
    std::vector<float> field(mb * (1 << 20) / sizeof(float), 1.0f);
    INFO(mb << " MB");
    CHECK(reinterpret_cast<std::uintptr_t>(field.data()) % kHugePage == 0);
    CHECK(field.back() == 1.0f);  // the whole array is usable
  }
  // Many small buffers: none of them gets a huge page to itself.
  std::size_t aligned = 0;
  std::vector<std::vector<char>> small;
  for (int k = 0; k < 64; ++k) {
    small.emplace_back(1 << 20);
    aligned += reinterpret_cast<std::uintptr_t>(small.back().data()) % kHugePage == 0;
  }
  CHECK(aligned < 8);
}
