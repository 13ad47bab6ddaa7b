// Seeded part planning: deterministic, portable, names independent of the seed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "raekit/orders/instances.hpp"
#include "raekit/orders/parse.hpp"

using namespace raekit::orders;

namespace {

Trial with_settings(double faulty_fraction, double belt_jitter) {
  Trial t = load_trial(std::string(RAEKIT_ARIAC_DIR) + "/ariac2019_qual_b_1.yaml");
  t.raekit.faulty_fraction = faulty_fraction;
  t.raekit.belt_jitter = belt_jitter;
  return t;
}

std::vector<bool> faulty_pattern(const std::vector<PartInstance>& parts) {
  std::vector<bool> v;
  for (const auto& p : parts) v.push_back(p.faulty);
  return v;
}

}  // namespace

TEST(Instances, U01IsPortableAndInRange) {
  EXPECT_EQ(u01(0), 0.0);
  EXPECT_EQ(u01(~0ULL), 1.0 - 0x1.0p-53);
  EXPECT_EQ(u01(1ULL << 63), 0.5);
  // mt19937_64 is fully specified: its 10000th output from the default seed is fixed.
  std::mt19937_64 rng;
  rng.discard(9999);
  const std::uint64_t x = rng();
  EXPECT_EQ(x, 9981545732273789042ULL);
  EXPECT_EQ(u01(x), static_cast<double>(x >> 11) / 9007199254740992.0);
}

TEST(Instances, SameSeedSameResultOtherSeedDiffers) {
  const Trial t = with_settings(0.5, 2.0);
  const auto a = plan_parts(t, 42), b = plan_parts(t, 42), c = plan_parts(t, 43);
  ASSERT_EQ(a.size(), 37u);
  EXPECT_EQ(faulty_pattern(a), faulty_pattern(b));
  EXPECT_NE(faulty_pattern(a), faulty_pattern(c));
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, c[i].name);  // names never depend on the seed
    EXPECT_EQ(a[i].spawn_time, b[i].spawn_time);
  }
}

TEST(Instances, FaultyFractionExtremesAndRate) {
  for (const auto& p : plan_parts(with_settings(0.0, 0), 5)) EXPECT_FALSE(p.faulty);
  for (const auto& p : plan_parts(with_settings(1.0, 0), 5)) EXPECT_TRUE(p.faulty);
  // Over many seeds, the fraction of faulty parts approaches 0.3.
  const Trial t = with_settings(0.3, 0);
  int n = 0, f = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed)
    for (const auto& p : plan_parts(t, seed)) {
      ++n;
      f += p.faulty;
    }
  EXPECT_NEAR(static_cast<double>(f) / n, 0.3, 0.02);
}

TEST(Instances, BeltJitterIsGaussianAndLeavesBinsAlone) {
  const Trial t = with_settings(0.0, 1.5);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed)
    for (const auto& p : plan_parts(t, seed)) {
      if (p.source != PartInstance::Source::Belt) {
        EXPECT_EQ(p.spawn_time, 0.0);
        continue;
      }
      const int k = std::stoi(p.name.substr(p.name.rfind('_') + 1)) - 2;  // pulley_part_2 -> 0
      const double d = p.spawn_time - 28.0 * (k + 1);
      sum += d;
      sum2 += d * d;
      ++n;
    }
  ASSERT_EQ(n, 3000);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.1);
  EXPECT_NEAR(sd, 1.5, 0.1);
  // No jitter: exact nominal times.
  for (const auto& p : plan_parts(with_settings(0.0, 0.0), 9))
    if (p.source == PartInstance::Source::Belt) {
      EXPECT_EQ(std::fmod(p.spawn_time, 28.0), 0.0);
    }
}

TEST(Instances, GoldenDrawsForSeed42) {
  // mt19937_64 + splitmix64 + u01 are specified bit for bit, so this pattern is the same on every
  // platform; a change here means every recorded experiment would change. The expected string
  // was cross-checked with an independent Python implementation of mt19937_64 and splitmix64.
  const auto parts = plan_parts(with_settings(0.5, 0.0), 42);
  std::string bits;
  for (const auto& p : parts) bits += p.faulty ? '1' : '0';
  EXPECT_EQ(bits, "0011100010101000110001110011000000010");
}

TEST(Instances, ListedFaultyPartsStayFaultyWithExtraDraws) {
  Trial t =
      load_trial(std::string(RAEKIT_ARIAC_DIR) + "/ariac2019_sample_not_enough_products.yaml");
  t.raekit.faulty_fraction = 0.2;
  // ARIAC's disk_part_126 and disk_part_72 (random_seed 1) are raekit's disk_part_1 and _4.
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const auto parts = plan_parts(t, seed);
    EXPECT_TRUE(parts[1].faulty && parts[1].ariac_name == "disk_part_126");
    EXPECT_TRUE(parts[4].faulty && parts[4].ariac_name == "disk_part_72");
  }
}
