// `raekit generate`'s trials, checked on the parsed files with checks of their own (not the
// generator's description, nor gen::detect_challenges, which test_detect.cpp checks).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <regex>
#include <set>
#include <sstream>

#include "raekit/common/error.hpp"
#include "raekit/domain/reach.hpp"
#include "raekit/sim/footprint.hpp"
#include "raekit/gen/generate.hpp"
#include "raekit/metrics/achievable.hpp"
#include "raekit/orders/instances.hpp"
#include "raekit/orders/parse.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/scene.hpp"

namespace {

using namespace raekit;
using gen::Challenge;
using orders::PartInstance;
namespace L = sim::layout;

const gen::Profile& profile(const std::string& name) {
  const gen::Profile* p = gen::find_profile(name);
  if (!p) throw std::invalid_argument("no profile " + name);
  return *p;
}

/// A generated trial, parsed, with its parts (faulty_products marked).
struct Parsed {
  gen::GeneratedTrial g;
  orders::Trial t;
  std::vector<PartInstance> parts;
};

/// Tests share trials (a cache keyed by profile and seed) to stay fast.
const Parsed& make(const std::string& prof, std::uint64_t seed) {
  static std::map<std::pair<std::string, std::uint64_t>, Parsed> cache;
  const auto key = std::make_pair(prof, seed);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  Parsed p;
  p.g = gen::generate_trial(profile(prof), seed);
  p.t = orders::parse_trial(p.g.yaml, p.g.file_name);
  p.parts = orders::plan_parts(p.t, 0);
  return cache.emplace(key, std::move(p)).first->second;
}

bool too_few(const Parsed& p) {
  const auto a = metrics::achievable_score(p.t, p.parts);
  return a.score < a.max;
}

/// The world point a cup takes part `p` at (its top face), for bins and spawns.
Eigen::Vector3d grasp_point(const PartInstance& p) {
  Eigen::Vector3d at = p.source == PartInstance::Source::Bin
                           ? Eigen::Vector3d(L::bin_corner(p.bin) + p.pose.xyz)
                           : sim::frame_to_world(p.frame, p.pose).xyz;
  at.z() += L::part_height(p.type);
  return at;
}

/// "A type only the other arm's bins hold": some shipment bound to agvN wants a type of which no
/// part is on the belt and no part in the bins or spawns is reachable by armN.
bool handoff(const Parsed& p) {
  for (const auto& o : p.t.orders)
    for (const auto& dest : o.destinations) {
      if (dest == "any") continue;
      const int arm = dest == "agv1" ? 1 : 2;
      for (const auto& prod : o.products) {
        bool any = false, reachable = false;
        for (const auto& part : p.parts) {
          if (part.type != prod.type) continue;
          any = true;
          if (part.source == PartInstance::Source::Belt)
            reachable = true;
          else if (domain::can_reach(arm, grasp_point(part)))
            reachable = true;
        }
        if (any && !reachable) return true;
      }
    }
  return false;
}

bool opposite(const orders::Trial& t) {
  for (const auto& o : t.orders) {
    std::set<std::string> d(o.destinations.begin(), o.destinations.end());
    if (d.count("agv1") && d.count("agv2")) return true;
    if (const orders::Order* base =
            o.replaces.empty() ? nullptr : orders::find_order(t, o.replaces))
      for (std::size_t k = 0; k < o.destinations.size() && k < base->destinations.size(); ++k)
        if (o.destinations[k] != "any" && base->destinations[k] != "any" &&
            o.destinations[k] != base->destinations[k])
          return true;
  }
  return false;
}

bool belt_only(const Parsed& p) {
  for (const auto& o : p.t.orders)
    for (const auto& prod : o.products) {
      bool belt = false, elsewhere = false;
      for (const auto& part : p.parts)
        if (part.type == prod.type)
          (part.source == PartInstance::Source::Belt ? belt : elsewhere) = true;
      if (belt && !elsewhere) return true;
    }
  return false;
}

/// The challenges the parsed trial holds, by the test's own reading of it.
gen::ChallengeSet observed(const Parsed& p) {
  gen::ChallengeSet c;
  auto set = [&](Challenge ch, bool on) {
    if (on) c.insert(ch);
  };
  const auto& t = p.t;
  set(Challenge::Faulty,
      std::any_of(p.parts.begin(), p.parts.end(), [](const PartInstance& x) { return x.faulty; }));
  int distinct = 0;
  bool flipped = false, update = false;
  for (const auto& o : t.orders) {
    distinct += o.replaces.empty();
    update = update || !o.replaces.empty();
    for (const auto& prod : o.products) flipped = flipped || prod.flipped();
  }
  set(Challenge::Flipped, flipped);
  set(Challenge::Drops, !t.drops.empty());
  set(Challenge::Blackout, t.blackout.has_value());
  set(Challenge::Update, update);
  set(Challenge::Interruption, distinct >= 2);
  set(Challenge::TooFew, too_few(p));
  set(Challenge::BeltOnlyType, belt_only(p));
  set(Challenge::Handoff, handoff(p));
  set(Challenge::OppositeAgvs, opposite(t));
  return c;
}

/// What ARIAC's files may hold: the warnings allowed are too-few's (an order wanting more parts
/// of a type than the cell has, as ARIAC's sample_not_enough_products).
void expect_clean(const Parsed& p) {
  static const std::regex short_in_cell(
      ".*wants \\d+ \\w+ over its shipments but the cell has \\d+");
  for (const auto& w : p.t.warnings) {
    EXPECT_TRUE(p.g.challenges.has(Challenge::TooFew) && std::regex_match(w, short_in_cell))
        << p.g.file_name << ": " << w;
  }
}

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() / ("raekit-gen-test-" + std::to_string(rd()));
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

// ---- determinism and names ----

TEST(Generate, SameSeedSameBytesOtherSeedOtherTrial) {
  const auto a = gen::generate_trial(profile("ariac2019-finals"), 7);
  const auto b = gen::generate_trial(profile("ariac2019-finals"), 7);
  const auto c = gen::generate_trial(profile("ariac2019-finals"), 8);
  EXPECT_EQ(a.yaml, b.yaml);
  EXPECT_NE(a.yaml, c.yaml);
  EXPECT_EQ(a.file_name, "gen_ariac2019-finals_7.yaml");
  // Another profile with the same seed is another trial.
  EXPECT_NE(gen::generate_trial(profile("easy"), 7).yaml, a.yaml);
}

// The bytes of three trials, pinned (FNV-1a 64 of the text, on Debian bookworm x86-64): a
// change here is either a change of the generator, and then the new values go in with it, or a
// platform where the generator is not portable (docs/generate.md, "Seeds and portability").
TEST(Generate, GoldenBytes) {
  auto fnv = [](const std::string& s) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
    return h;
  };
  EXPECT_EQ(fnv(gen::generate_trial(profile("easy"), 1).yaml), 0x48dc15c5ec2005e6ULL);
  EXPECT_EQ(fnv(gen::generate_trial(profile("ariac2019-finals"), 1).yaml), 0x1e75b5244eec04a8ULL);
  EXPECT_EQ(fnv(gen::generate_trial(profile("stress"), 1).yaml), 0xd078431c14e29b9dULL);
}

TEST(Generate, FileIOfACallUsesSeedNPlusI) {
  TempDir ten, one;
  gen::GenerateOptions o;
  o.seed = 0;
  o.count = 10;
  o.out_dir = ten.path;
  std::vector<std::uint64_t> seeds;
  gen::generate_files(o, [&](const gen::GeneratedTrial& g) { seeds.push_back(g.seed); });
  EXPECT_EQ(seeds, (std::vector<std::uint64_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  o.seed = 5;
  o.count = 1;
  o.out_dir = one.path;
  gen::generate_files(o);
  const std::string name = "gen_ariac2019-finals_5.yaml";
  ASSERT_TRUE(std::filesystem::exists(one.path / name));
  EXPECT_EQ(slurp(one.path / name), slurp(ten.path / name));
  EXPECT_EQ(slurp(one.path / name), gen::generate_trial(profile("ariac2019-finals"), 5).yaml);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(ten.path), {}), 10);
}

TEST(Generate, HeaderCommentNamesProfileSeedAndChallenges) {
  const auto g = gen::generate_trial(profile("stress"), 3);
  const std::string first = g.yaml.substr(0, g.yaml.find('\n'));
  EXPECT_EQ(first,
            "# raekit generate: profile stress seed 3; challenges: " + g.challenges.to_string());
  EXPECT_EQ(gen::generate_trial(profile("easy"), 3).yaml.substr(0, 56),
            "# raekit generate: profile easy seed 3; challenges: none");
  // ARIAC's keys only: nothing of raekit's own.
  EXPECT_EQ(g.yaml.find("raekit:"), std::string::npos);
}

TEST(Generate, OptionsRejectBadValues) {
  gen::GenerateOptions o;
  o.profile = "nope";
  EXPECT_THROW(o.validate(), InputError);
  o.profile = "easy";
  o.count = 0;
  EXPECT_THROW(o.validate(), InputError);
  o.count = gen::kMaxCount + 1;
  EXPECT_THROW(o.validate(), InputError);
  o.count = 2;
  o.seed = std::numeric_limits<std::uint64_t>::max();
  EXPECT_THROW(o.validate(), InputError);
  o.count = 1;
  EXPECT_NO_THROW(o.validate());
  try {
    o.profile = "nope";
    o.validate();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown profile 'nope' (known: ariac2019-finals, easy"),
              std::string::npos)
        << e.what();
  }
}

// ---- profiles ----

TEST(Generate, ProfileTableHasOneIsolatedProfilePerChallenge) {
  std::set<std::string> names;
  for (const auto& p : gen::profiles()) EXPECT_TRUE(names.insert(p.name).second) << p.name;
  for (Challenge c : gen::all_challenges()) {
    const gen::Profile* p = gen::find_profile(gen::challenge_name(c));
    ASSERT_NE(p, nullptr) << gen::challenge_name(c);
    for (Challenge d : gen::all_challenges()) EXPECT_EQ(p->chance_of(d), c == d ? 1.0 : 0.0);
  }
  EXPECT_EQ(gen::profiles().front().name, gen::kDefaultProfile);
  gen::Profile bad = gen::profiles().front();
  bad.products = {1, 9};  // the 2019 specification: up to 8 products per shipment
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = gen::profiles().front();
  bad.chance[0] = 1.5;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(Generate, EachChallengeProfileHoldsItsChallengeAlone) {
  for (Challenge c : gen::all_challenges())
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
      const Parsed& p = make(std::string(gen::challenge_name(c)), seed);
      gen::ChallengeSet want;
      want.insert(c);
      EXPECT_EQ(observed(p).to_string(), want.to_string()) << p.g.file_name;
      EXPECT_EQ(p.g.challenges.to_string(), want.to_string());
      expect_clean(p);
    }
}

TEST(Generate, EasyHasNoChallengeOneShipmentBinsOnly) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Parsed& p = make("easy", seed);
    EXPECT_EQ(observed(p).to_string(), "none") << p.g.file_name;
    ASSERT_EQ(p.t.orders.size(), 1u);
    EXPECT_EQ(p.t.orders[0].shipment_count, 1);
    EXPECT_TRUE(p.t.belt.empty());
    EXPECT_TRUE(p.t.spawns.empty());
    EXPECT_TRUE(p.t.warnings.empty());
  }
}

TEST(Generate, StressHasEveryChallengeAtTheMaxima) {
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const Parsed& p = make("stress", seed);
    EXPECT_EQ(observed(p).size(), gen::kNumChallenges)
        << p.g.file_name << ": " << observed(p).to_string();
    ASSERT_EQ(p.t.orders.size(), 3u);  // order_0, its update, order_1
    for (const auto& o : p.t.orders) {
      EXPECT_EQ(o.shipment_count, 2) << o.id;
      if (o.replaces.empty()) {
        EXPECT_EQ(o.products.size(), 8u) << o.id;
      }
    }
    EXPECT_TRUE(p.t.warnings.empty()) << p.t.warnings.front();
  }
}

// ---- the default profile: the finals mix ----

TEST(Generate, FinalsMixCoversEveryChallengeWithinTheSpecification) {
  std::map<Challenge, int> seen;
  int none = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Parsed& p = make("ariac2019-finals", seed);
    const gen::ChallengeSet c = observed(p);
    EXPECT_EQ(c.to_string(), p.g.challenges.to_string()) << p.g.file_name;
    for (Challenge ch : c.items()) ++seen[ch];
    none += c.empty();
    expect_clean(p);
    // The 2019 finals specification: 500 s, one or two orders (plus an update), one or two
    // shipments each, up to 8 products per shipment, ARIAC 2019's format.
    EXPECT_EQ(p.t.year, 2019);
    EXPECT_EQ(p.t.time_limit, 500.0);
    int distinct = 0;
    for (const auto& o : p.t.orders) {
      distinct += o.replaces.empty();
      EXPECT_GE(o.shipment_count, 1);
      EXPECT_LE(o.shipment_count, 2);
      EXPECT_GE(o.products.size(), 1u);
      EXPECT_LE(o.products.size(), 8u);
    }
    EXPECT_LE(distinct, 2);
    EXPECT_LE(p.t.orders.size(), 3u);
  }
  for (Challenge c : gen::all_challenges())
    EXPECT_GE(seen[c], 10) << gen::challenge_name(c) << " in 200 trials";
  EXPECT_GE(none, 1);  // final_01 has no challenge: some trials have none
}

// ---- properties of each challenge ----

TEST(Generate, FaultyNamesMarkExistingPartsByAriacsNames) {
  int checked = 0;
  for (const std::string prof : {"faulty", "ariac2019-finals"})
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
      const Parsed& p = make(prof, seed);
      if (p.t.faulty.empty()) continue;
      const auto fr = orders::resolve_faulty(p.t);
      EXPECT_TRUE(fr.warnings.empty()) << p.g.file_name << ": " << fr.warnings.front();
      for (const auto& name : p.t.faulty) {
        // The name is ARIAC's (gear.py's) name of a bin or spawn part of the trial.
        const auto it = std::find_if(p.parts.begin(), p.parts.end(), [&](const PartInstance& x) {
          return x.ariac_name == name && x.source != PartInstance::Source::Belt;
        });
        ASSERT_NE(it, p.parts.end()) << p.g.file_name << ": " << name;
        EXPECT_TRUE(it->faulty);
        EXPECT_EQ(name.rfind(it->type + "_", 0), 0u) << name;
        ++checked;
      }
    }
  EXPECT_GT(checked, 40);
}

TEST(Generate, TooFewIsBelowTheMaximumEveryOtherTrialReachesIt) {
  for (const std::string prof : {"too-few", "ariac2019-finals", "faulty", "belt-only-type"})
    for (std::uint64_t seed = 0; seed < 25; ++seed) {
      const Parsed& p = make(prof, seed);
      const auto a = metrics::achievable_score(p.t, p.parts);
      if (p.g.challenges.has(Challenge::TooFew)) {
        EXPECT_LT(a.score, a.max) << p.g.file_name;
      } else {
        EXPECT_EQ(a.score, a.max) << p.g.file_name;
      }
    }
}

TEST(Generate, FlippedTargetsArePulleysWithRollPi) {
  for (const std::string prof : {"flipped", "stress", "ariac2019-finals"})
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      const Parsed& p = make(prof, seed);
      int flipped = 0;
      for (const auto& o : p.t.orders)
        for (const auto& prod : o.products) {
          if (!prod.flipped()) {
            EXPECT_EQ(prod.pose.rpy.x(), 0.0);
            EXPECT_EQ(prod.pose.rpy.y(), 0.0);
            continue;
          }
          ++flipped;
          EXPECT_EQ(prod.type, "pulley_part") << p.g.file_name;
          EXPECT_NEAR(prod.pose.rpy.x(), std::numbers::pi, 1e-12);
          EXPECT_EQ(prod.pose.rpy.y(), 0.0);
        }
      EXPECT_EQ(flipped > 0, p.g.challenges.has(Challenge::Flipped)) << p.g.file_name;
    }
}

TEST(Generate, HandoffTrialsWantATypeOnlyTheOtherArmsBinsHold) {
  std::set<int> directions;  // the AGV the hand-off type is wanted on
  for (const std::string prof : {"handoff", "stress"})
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      const Parsed& p = make(prof, seed);
      ASSERT_TRUE(handoff(p)) << p.g.file_name;
      for (const auto& o : p.t.orders)
        for (const auto& dest : o.destinations)
          for (const auto& prod : o.products) {
            if (dest == "any") continue;
            const int arm = dest == "agv1" ? 1 : 2;
            bool only_other = true;
            for (const auto& part : p.parts)
              if (part.type == prod.type)
                only_other = only_other && part.source != PartInstance::Source::Belt &&
                             !domain::can_reach(arm, grasp_point(part)) &&
                             domain::can_reach(3 - arm, grasp_point(part));
            if (only_other) directions.insert(arm);
          }
    }
  EXPECT_EQ(directions, (std::set<int>{1, 2}));  // hand-offs both ways
}

TEST(Generate, OppositeAgvTrialsSendOneOrderToBothAgvs) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Parsed& p = make("opposite-agvs", seed);
    EXPECT_TRUE(opposite(p.t)) << p.g.file_name;
    EXPECT_FALSE(handoff(p)) << p.g.file_name;  // each type is where both arms reach
  }
}

TEST(Generate, BeltOnlyTypeArrivesInTimeAndIsInNoBin) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Parsed& p = make("belt-only-type", seed);
    EXPECT_TRUE(belt_only(p)) << p.g.file_name;
    EXPECT_GE(p.t.belt_cycles, 3);
    for (const auto& part : p.parts)
      if (part.source == PartInstance::Source::Belt) {
        EXPECT_LT(part.spawn_time, 340.0);
      }
    // Arrivals of one cycle at distinct times 3 s apart at least (they spawn at one spot).
    for (std::size_t i = 1; i < p.t.belt.size(); ++i)
      EXPECT_GE(p.t.belt[i].time - p.t.belt[i - 1].time, 3.0) << p.g.file_name;
    EXPECT_GE(p.t.belt.front().time, 3.0);
  }
}

TEST(Generate, AnnouncementsByProductsCanTrigger) {
  // sim/events.hpp's rule: a tray holds one shipment of the order before; the count of its
  // products wanted (or not) by the next order's multiset must reach the value.
  for (const std::string prof : {"update", "interruption", "stress", "ariac2019-finals"})
    for (std::uint64_t seed = 0; seed < 15; ++seed) {
      const Parsed& p = make(prof, seed);
      for (std::size_t i = 1; i < p.t.orders.size(); ++i) {
        const auto& next = p.t.orders[i];
        if (next.condition == orders::AnnouncementCondition::Time) {
          EXPECT_GT(next.condition_value, 0.0);
          EXPECT_LT(next.condition_value, p.t.time_limit);
          continue;
        }
        // The order in progress before it: order_0's latest version.
        const orders::Order& prev = p.t.orders[i - 1];
        std::map<std::string, int> want;
        for (const auto& x : next.products) want[x.type] += next.shipment_count;
        int matched = 0;
        for (const auto& x : prev.products)
          if (want[x.type] > 0) --want[x.type], ++matched;
        const int limit = next.condition == orders::AnnouncementCondition::WantedProducts
                              ? matched
                              : static_cast<int>(prev.products.size()) - matched;
        EXPECT_GE(next.condition_value, 1.0);
        EXPECT_LE(next.condition_value, limit) << p.g.file_name << " " << next.id;
      }
    }
}

// ---- geometry ----

TEST(Generate, TrayTargetsFitTheTrayAndDoNotOverlap) {
  for (const std::string prof : {"stress", "ariac2019-finals"})
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      const Parsed& p = make(prof, seed);
      for (const auto& o : p.t.orders) {
        std::vector<sim::Placed> placed;
        for (const auto& prod : o.products) {
          const sim::Placed c{sim::footprint(prod.type), prod.pose.xyz.x(), prod.pose.xyz.y(),
                              prod.pose.rpy.z()};
          EXPECT_TRUE(sim::inside(c, -L::kTraySizeX / 2, L::kTraySizeX / 2, -L::kTraySizeY / 2,
                                  L::kTraySizeY / 2, 0.005))
              << p.g.file_name << " " << o.id << " " << prod.name;
          for (const auto& q : placed)
            EXPECT_FALSE(sim::overlap(c, q, 0.015))
                << p.g.file_name << " " << o.id << " " << prod.name;
          placed.push_back(c);
        }
      }
    }
}

TEST(Generate, BinPartsFitTheBinsApartWithoutClamping) {
  for (const std::string prof : {"stress", "ariac2019-finals", "easy"})
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      const Parsed& p = make(prof, seed);
      std::map<int, std::vector<sim::Placed>> bins;
      for (const auto& part : p.parts) {
        if (part.source == PartInstance::Source::Belt) continue;
        Pose in_bin = part.pose;
        int bin = part.bin;
        if (part.source == PartInstance::Source::Spawn) {  // world frame: which bin it lies in
          ASSERT_EQ(part.frame, "world");
          for (int b = 1; b <= 6; ++b)
            if (std::abs(part.pose.xyz.y() - L::kBinY[static_cast<std::size_t>(b - 1)]) < 0.3)
              bin = b;
          ASSERT_GT(bin, 0) << p.g.file_name << " " << part.name;
          in_bin.xyz -= L::bin_corner(bin);
          EXPECT_NEAR(in_bin.xyz.z(), 0.0, 1e-9);
        }
        const sim::Placed c{sim::footprint(part.type), in_bin.xyz.x(), in_bin.xyz.y(),
                            in_bin.rpy.z()};
        EXPECT_TRUE(sim::inside(c, 0, L::kBinSize, 0, L::kBinSize, 0.01))
            << p.g.file_name << " " << part.name;
        // sim::in_bin would clamp a part on the wall; none is.
        if (part.source == PartInstance::Source::Bin) {
          EXPECT_TRUE(sim::in_bin(part.type, part.pose).xyz.isApprox(part.pose.xyz)) << part.name;
        }
        for (const auto& q : bins[bin])
          EXPECT_FALSE(sim::overlap(c, q, 0.01)) << p.g.file_name << " " << part.name;
        bins[bin].push_back(c);
      }
    }
}

TEST(Footprint, DiscsAndBoxes) {
  const sim::Footprint gear = sim::footprint("gear_part"), rod = sim::footprint("piston_rod_part");
  EXPECT_TRUE(gear.disc());
  EXPECT_FALSE(rod.disc());
  EXPECT_THROW((void)sim::footprint("bolt"), std::invalid_argument);
  const double r = L::kGearRadius;
  EXPECT_TRUE(sim::overlap({gear, 0, 0, 0}, {gear, 2 * r - 0.001, 0, 0}, 0));
  EXPECT_FALSE(sim::overlap({gear, 0, 0, 0}, {gear, 2 * r + 0.001, 0, 0}, 0));
  EXPECT_TRUE(sim::overlap({gear, 0, 0, 0}, {gear, 2 * r + 0.001, 0, 0}, 0.01));
  // A rod (0.059 x 0.161) along y beside another: apart by x; turned by pi/2 they meet.
  EXPECT_FALSE(sim::overlap({rod, 0, 0, 0}, {rod, 0.07, 0, 0}, 0));
  EXPECT_TRUE(sim::overlap({rod, 0, 0, 0}, {rod, 0.07, 0, std::numbers::pi / 2}, 0));
  // A disc by a box's corner: the separating axis of the boxes alone would not tell.
  const double c = L::kPistonRodX / 2 + r * 0.75, d = L::kPistonRodY / 2 + r * 0.75;
  EXPECT_FALSE(sim::overlap({gear, c, d, 0}, {rod, 0, 0, 0}, 0));
  // clearance: the gap overlap() tests, measured.
  EXPECT_NEAR(sim::clearance({gear, 0, 0, 0}, {gear, 0.1, 0, 0}), 0.1 - 2 * r, 1e-12);
  EXPECT_NEAR(sim::clearance({gear, 0.1, 0, 0}, {rod, 0, 0, 0}), 0.1 - L::kPistonRodX / 2 - r,
              1e-12);
  EXPECT_NEAR(sim::clearance({gear, c, d, 0}, {rod, 0, 0, 0}),
              std::hypot(c - L::kPistonRodX / 2, d - L::kPistonRodY / 2) - r, 1e-12);
  EXPECT_NEAR(sim::clearance({gear, 0, 0.01, 0}, {rod, 0, 0, 0}), -L::kPistonRodX / 2 - r, 1e-12)
      << "centre inside the box: as deep as its nearest side";
  // Turned by pi/2 the rod's long side faces x.
  EXPECT_NEAR(sim::clearance({gear, 0.1, 0, 0}, {rod, 0, 0, std::numbers::pi / 2}),
              0.1 - L::kPistonRodY / 2 - r, 1e-12);
  for (double g : {-0.01, 0.0, 0.01}) {
    const sim::Placed a{gear, 0.05, 0.09, 0}, b{rod, 0, 0, 0.3};
    EXPECT_EQ(sim::overlap(a, b, g), sim::clearance(a, b) < g) << g;
  }
  const Eigen::Vector2d h = sim::half_extents(rod, std::numbers::pi / 2);
  EXPECT_NEAR(h.x(), L::kPistonRodY / 2, 1e-12);
  EXPECT_NEAR(h.y(), L::kPistonRodX / 2, 1e-12);
  EXPECT_TRUE(sim::inside({gear, 0.1, 0.1, 0}, 0, 0.6, 0, 0.6, 0.05));
  EXPECT_FALSE(sim::inside({gear, 0.05, 0.1, 0}, 0, 0.6, 0, 0.6, 0.05));
}
