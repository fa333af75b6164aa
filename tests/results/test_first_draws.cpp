// FirstDraws (app/batch/first_draws.hpp): the numbers of std::mt19937_64, bit for bit, before and
// after the standard engine takes over at draw 156, and the draws of ntrailer/random.hpp on it.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "first_draws.hpp"
#include "ntrailer/random.hpp"

namespace ntrailer {
namespace {

std::vector<std::uint64_t> first_draws_seeds() {
  std::vector<std::uint64_t> s{0, 1, 2, 5489, 0x7fffffffffffffffULL, 0xffffffffffffffffULL};
  std::mt19937_64 pick(20261217);
  for (int i = 0; i < 200; ++i) s.push_back(pick());
  return s;
}

TEST(FirstDraws, TheStandardEnginesNumbers) {
  for (const std::uint64_t seed : first_draws_seeds()) {
    std::mt19937_64 want(seed);
    FirstDraws got(seed);
    for (int k = 0; k < 700; ++k) ASSERT_EQ(got(), want()) << "seed " << seed << ", draw " << k;
  }
}

TEST(FirstDraws, UniformAndNormalAsOnTheStandardEngine) {
  for (const std::uint64_t seed : first_draws_seeds()) {
    std::mt19937_64 want(seed);
    FirstDraws got(seed);
    for (int k = 0; k < 100; ++k) {  // 1 + 2 numbers per step: past draw 156 too
      ASSERT_EQ(uniform01(got), uniform01(want)) << "seed " << seed << ", step " << k;
      ASSERT_EQ(standard_normal(got), standard_normal(want)) << "seed " << seed << ", step " << k;
    }
  }
}

}  // namespace
}  // namespace ntrailer
