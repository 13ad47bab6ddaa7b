// ARIAC's part names: CPython 2.7's random stream and dict order (py27.hpp), gear.py's numbering
// (ariac_names.hpp), and every entry of ARIAC's faulty-identity golden file, read in place.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fmt/format.h>
#include <set>

#include "raekit/orders/ariac_names.hpp"
#include "raekit/orders/instances.hpp"
#include "raekit/orders/parse.hpp"
#include "raekit/orders/py27.hpp"

using namespace raekit::orders;

namespace {

std::string ariac_path(const std::string& rel) { return std::string(RAEKIT_ARIAC_DIR) + "/" + rel; }

/// How faulty_identity.yaml describes a part.
std::string describe(const PartInstance& p) {
  switch (p.source) {
    case PartInstance::Source::Bin:
      return fmt::format("{} {} grid({},{})", p.frame, p.type, p.grid_x, p.grid_y);
    case PartInstance::Source::Spawn: return fmt::format("{} {}", p.spawn_frame, p.spawn);
    case PartInstance::Source::Belt:
      return fmt::format("belt pool object {} (0-based per type)", p.ariac_name);
  }
  return "";
}

}  // namespace

// Reference values from CPython (random() and getrandbits(32) of int seeds are the same stream in
// 2.7 and 3.x; 2.7's sample is the pool branch, replayed over random()).
TEST(Py27Random, RandomMatchesCPython) {
  py27::Random r1(1);
  EXPECT_EQ(r1.random(), 0.13436424411240122);
  EXPECT_EQ(r1.random(), 0.8474337369372327);
  py27::Random r0(0);
  EXPECT_EQ(r0.random(), 0.8444218515250481);
  py27::Random rneg(-7);  // seeded by |seed|
  EXPECT_EQ(rneg.random(), 0.32383276483316237);
  py27::Random rbig(1099511627779);  // two 32-bit key words
  EXPECT_EQ(rbig.random(), 0.21978710637116716);
  py27::Random r(12345);
  EXPECT_EQ(r.next_u32(), 1789368711u);
  EXPECT_EQ(r.next_u32(), 3146859322u);
  EXPECT_EQ(r.next_u32(), 43676229u);
}

TEST(Py27Random, SampleOf150IsThePoolBranch) {
  py27::Random r(1);
  const std::vector<long> s = r.sample_range(150, 150);
  ASSERT_EQ(s.size(), 150u);
  EXPECT_EQ(std::vector<long>(s.begin(), s.begin() + 12),
            (std::vector<long>{20, 126, 113, 37, 72, 65, 93, 112, 13, 3, 117, 60}));
  std::vector<long> sorted = s;
  std::sort(sorted.begin(), sorted.end());
  for (long i = 0; i < 150; ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i);
  // The gear slice of seed 5 (ARIAC's faulty_parts_randomized case: gear_part_75 is the second).
  py27::Random r5(5);
  const std::vector<long> s5 = r5.sample_range(150, 150);
  EXPECT_EQ(std::vector<long>(s5.begin() + 60, s5.begin() + 64),
            (std::vector<long>{67, 75, 141, 100}));
}

TEST(Py27Random, SampleOfFewFromManyIsTheSetBranch) {
  // n = 2000 > setsize 21 + 4^ceil(log4(30)) = 85: draws int(random() * n), redrawn on repeats.
  py27::Random a(3), b(3);
  const std::vector<long> s = a.sample_range(2000, 10);
  for (long v : s) EXPECT_EQ(v, static_cast<long>(b.random() * 2000));  // no repeat in 10 here
}

TEST(Py27Dict, StrHashIsCPython27s) {
  EXPECT_EQ(py27::str_hash(""), 0);
  EXPECT_EQ(py27::str_hash("a"), 12416037344LL);
  EXPECT_EQ(py27::str_hash("abc"), 1453079729188098211LL);
  EXPECT_EQ(py27::str_hash("models_over_bins"), -9145664312793203656LL);
}

TEST(Py27Dict, IterationOrderIsSlotOrder) {
  // Python 2.7: {'a': 1, 'b': 2, 'c': 3} iterates a, c, b.
  py27::Dict d;
  for (const char* k : {"a", "b", "c"}) d.set(k);
  EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "c", "b"}));
  d.set("a");  // an existing key keeps its slot
  EXPECT_EQ(d.size(), 3u);
  EXPECT_EQ(py27::yaml_mapping_order({"a", "b", "c"}), (std::vector<std::string>{"a", "c", "b"}));
  // Many keys: every key comes out once, whatever the resizes.
  std::vector<std::string> many;
  for (int i = 0; i < 100; ++i) many.push_back(fmt::format("part_{}", i));
  std::vector<std::string> order = py27::yaml_mapping_order(many);
  std::sort(order.begin(), order.end());
  std::sort(many.begin(), many.end());
  EXPECT_EQ(order, many);
}

TEST(AriacNames, IdsAreOneToThirtyWithoutSeedAndThePermutationWithIt) {
  Trial t;
  std::vector<long> one_to_30;
  for (long i = 1; i <= 30; ++i) one_to_30.push_back(i);
  EXPECT_EQ(ariac_ids(t, "gear_part"), one_to_30);
  t.random_seed = 1;
  const std::vector<long> disks = ariac_ids(t, "disk_part");  // the first slice of 30
  EXPECT_EQ(std::vector<long>(disks.begin(), disks.begin() + 3), (std::vector<long>{20, 126, 113}));
  EXPECT_TRUE(ariac_ids(t, "no_such_part").empty());
}

TEST(AriacNames, BeltPartsArePoolObjectsFromZero) {
  const Trial t = load_trial(ariac_path("ariac2019_qual_b_1.yaml"));
  std::map<std::string, int> next;
  for (const auto& p : nominal_parts(t)) {
    if (p.source != PartInstance::Source::Belt) continue;
    EXPECT_EQ(p.belt_index, next[p.type]++);
    EXPECT_EQ(p.ariac_name, fmt::format("{}_{}", p.type, p.belt_index));
  }
  EXPECT_FALSE(next.empty());
}

TEST(AriacNames, AFaultyNameMarkingNothingIsAWarning) {
  const Trial t = parse_trial(R"(
orders:
  order_0:
    announcement_condition: time
    announcement_condition_value: 0
    products:
      part_0: {type: gear_part, pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}}
models_over_bins:
  bin1:
    models:
      gear_part: {xyz_start: [0.1, 0.1, 0], xyz_end: [0.2, 0.1, 0], num_models_x: 2, num_models_y: 1}
faulty_products: [gear_part_0, gear_part_2]
)",
                              "t.yaml");
  // No random_seed: ids 1 and 2. gear_part_0 is raekit's id of the first gear, not ARIAC's name.
  const FaultyResolution fr = resolve_faulty(t);
  EXPECT_EQ(fr.names, (std::vector<std::string>{"gear_part_1"}));
  ASSERT_EQ(fr.warnings.size(), 1u);
  EXPECT_EQ(fr.warnings[0], "t.yaml:12: faulty part 'gear_part_0' marks no part: ARIAC names this "
                            "trial's gear_parts gear_part_1, gear_part_2");
}

// Every entry of ARIAC's golden file: the parts a faulty name marks in ARIAC (gear.py emulated
// under CPython 2.7.18) are the parts it marks here.
TEST(AriacNames, FaultyIdentityMatchesAriacOnEveryGoldenEntry) {
  const YAML::Node golden = YAML::LoadFile(ariac_path("scoring/2019/faulty_identity.yaml"));
  ASSERT_TRUE(golden.IsSequence());
  ASSERT_EQ(golden.size(), 19u);
  for (const auto& e : golden) {
    const std::string file = e["file"].as<std::string>();
    const std::string name = e["faulty"].as<std::string>();
    SCOPED_TRACE(file + " " + name);
    const Trial t = load_trial(ariac_path(file));
    std::set<std::string> want;
    for (const auto& w : e["ariac"]) want.insert(w.as<std::string>());
    std::set<std::string> got;
    const std::vector<PartInstance> parts = nominal_parts(t);
    for (const auto& p : parts)
      if (p.ariac_name == name) got.insert(describe(p));
    EXPECT_EQ(got, want);
    // And resolve_faulty marks them.
    const FaultyResolution fr = resolve_faulty(t);
    for (const auto& p : parts) {
      if (p.ariac_name != name) continue;
      EXPECT_NE(std::find(fr.names.begin(), fr.names.end(), p.name), fr.names.end()) << p.name;
    }
  }
}

TEST(AriacNames, AFaultyTypeTheTrialLacksIsAWarning) {
  // ARIAC accepts it (2020's qual_a_2 lists a red gasket it has none of) and marks nothing.
  const std::string path = std::string(RAEKIT_SOURCE_DIR) + "/tests/data/orders/faulty_type_absent.yaml";
  const Trial t = load_trial(path);
  const FaultyResolution fr = resolve_faulty(t);
  EXPECT_EQ(fr.names, (std::vector<std::string>{"gear_part_0"}));  // ARIAC's gear_part_1
  ASSERT_EQ(fr.warnings.size(), 1u);
  EXPECT_EQ(fr.warnings[0], path + ":26: faulty part 'pulley_part_0' marks no part: the trial has "
                                   "no pulley_part");
}
