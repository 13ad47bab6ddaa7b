// RAE's arbitrary choice: seeded, portable, deterministic given (seed, decision index).
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "acting/memory_platform.hpp"
#include "raekit/acting/engine.hpp"
#include "raekit/acting/program.hpp"
#include "raekit/common/random.hpp"
#include "raekit/planning/selector.hpp"

using namespace raekit;
using namespace raekit::acting;
using planning::ArbitrarySelector;

namespace {
struct Empty : CloneableState<Empty> {};

std::vector<std::size_t> draws(std::uint64_t seed, std::size_t n, std::uint64_t count) {
  const ArbitrarySelector sel(seed);
  std::vector<std::size_t> out;
  for (std::uint64_t d = 0; d < count; ++d) out.push_back(sel.pick(d, n));
  return out;
}

/// The toy domain: task t has four methods; the first three fail. A run's trace for a seed.
std::vector<std::string> run_trace(std::uint64_t seed) {
  Empty state;
  acting::testing::MemoryPlatform platform(state);
  MethodLibrary lib;
  for (int i = 0; i < 4; ++i) {
    const std::string c = "c" + std::to_string(i);
    lib.add(
        MethodTemplate{.name = "m" + std::to_string(i), .task = "t", .body = program({cmd(c)})});
    if (i < 3) platform.fail_always(c, "broken");
  }
  ArbitrarySelector sel(seed);
  TraceRecorder trace;
  Engine engine(lib, platform, sel, state);
  engine.add_listener(trace);
  engine.post_task({"t", {}});
  engine.post_task({"t", {}});
  engine.run(100);
  EXPECT_TRUE(engine.idle());
  EXPECT_EQ(engine.stats().stacks_succeeded, 2u);
  return trace.lines();
}
}  // namespace

TEST(ArbitrarySelector, SplitMix64MatchesTheReferenceSequence) {
  // The reference generator's first outputs from state 0: x += golden, then the mix.
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(0x9e3779b97f4a7c15ULL), 0x6e789e6aa1b965f4ULL);
  std::uint64_t state = 0;  // the generator form: the same sequence
  EXPECT_EQ(splitmix64_next(state), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64_next(state), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(splitmix64_next(state), 0x06c45d188009454fULL);
  EXPECT_EQ(derive_seed(7, 1, 2), splitmix64(splitmix64(7 ^ 1) ^ 2));
}

TEST(ArbitrarySelector, DeterministicBySeedAndDecision) {
  EXPECT_EQ(draws(42, 5, 200), draws(42, 5, 200));
  EXPECT_NE(draws(42, 5, 200), draws(43, 5, 200));
  // Depends only on (seed, decision, n): not on call history.
  const ArbitrarySelector sel(7);
  const std::size_t at10 = sel.pick(10, 6);
  for (int i = 0; i < 5; ++i) (void)sel.pick(static_cast<std::uint64_t>(i), 6);
  EXPECT_EQ(sel.pick(10, 6), at10);
  EXPECT_EQ(sel.seed(), 7u);
}

TEST(ArbitrarySelector, InRangeAndRoughlyUniform) {
  const std::vector<std::size_t> d = draws(1, 3, 30000);
  std::map<std::size_t, int> count;
  for (std::size_t k : d) {
    ASSERT_LT(k, 3u);
    ++count[k];
  }
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_GT(count[k], 9000) << k;
    EXPECT_LT(count[k], 11000) << k;
  }
  for (std::size_t k : draws(5, 1, 100)) EXPECT_EQ(k, 0u);
  EXPECT_THROW((void)ArbitrarySelector(1).pick(0, 0), std::invalid_argument);
}

TEST(ArbitrarySelector, ChooseUsesTheDecisionIndex) {
  Empty state;
  std::vector<MethodInstance> candidates(4);
  ArbitrarySelector sel(99);
  for (std::uint64_t d = 0; d < 50; ++d) {
    ChoiceContext ctx;
    ctx.decision = d;
    EXPECT_EQ(sel.choose({"t", {}}, candidates, state, ctx), sel.pick(d, 4));
  }
}

TEST(ArbitrarySelector, EngineRunsAreReproducibleFromTheSeed) {
  EXPECT_EQ(run_trace(3), run_trace(3));
  std::set<std::vector<std::string>> distinct;
  for (std::uint64_t seed = 0; seed < 12; ++seed) distinct.insert(run_trace(seed));
  EXPECT_GT(distinct.size(), 2u);  // different seeds choose differently
}
