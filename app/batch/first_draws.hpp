// The first numbers of std::mt19937_64 without its whole state. A sweep's plan seeds one engine
// per run and draws one or two numbers from it (the run's random overrides); the standard engine
// computes all 312 words of its state when seeded and all 312 again (the twist) at its first draw:
// 78 % of the plan's instructions, in the serial start of the sweep. Draw k (k < 156) needs only
// the seeded words k, k + 1 and k + 156, so the words are computed as far as the draws need them;
// from draw 156 on the standard engine takes over. The numbers are the standard engine's, bit for
// bit (tests/results/test_first_draws.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <random>

namespace ntrailer {

class FirstDraws {
 public:
  using result_type = std::uint64_t;
  explicit FirstDraws(result_type seed) { x_[0] = seed; }
  static constexpr result_type min() { return std::mt19937_64::min(); }
  static constexpr result_type max() { return std::mt19937_64::max(); }
  result_type operator()();

 private:
  static constexpr std::size_t kShift = std::mt19937_64::shift_size;  // 156 (m); the state has 312 words (n)
  std::array<result_type, std::mt19937_64::state_size> x_{};  // the seeded words 0 ... seeded_ - 1
  std::size_t seeded_ = 1, drawn_ = 0;
  std::unique_ptr<std::mt19937_64> rest_;  // from draw kShift on (rarely: not on the stack of every plan)
};

inline FirstDraws::result_type FirstDraws::operator()() {
  using E = std::mt19937_64;
  const std::size_t k = drawn_++;
  if (k >= kShift) {  // the words twisted so far are needed too: the standard engine, advanced to here
    if (!rest_) {
      rest_ = std::make_unique<std::mt19937_64>(x_[0]);
      rest_->discard(kShift);
    }
    return (*rest_)();
  }
  for (; seeded_ <= k + kShift; ++seeded_) {  // E::seed's recurrence, as far as needed
    const result_type p = x_[seeded_ - 1];
    x_[seeded_] = E::initialization_multiplier * (p ^ (p >> (E::word_size - 2))) + seeded_;
  }
  constexpr result_type upper = ~result_type() << E::mask_bits, lower = ~upper;
  const result_type y = (x_[k] & upper) | (x_[k + 1] & lower);  // E's twist of word k
  result_type z = x_[k + kShift] ^ (y >> 1) ^ ((y & 1) ? E::xor_mask : 0);
  z ^= (z >> E::tempering_u) & E::tempering_d;  // E's tempering
  z ^= (z << E::tempering_s) & E::tempering_b;
  z ^= (z << E::tempering_t) & E::tempering_c;
  return z ^ (z >> E::tempering_l);
}

}  // namespace ntrailer
