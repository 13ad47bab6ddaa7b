// gen::detect_challenges on ARIAC's own 2019 trials, whose challenges their comments state.
#include <gtest/gtest.h>

#include <string>

#include "raekit/gen/challenges.hpp"
#include "raekit/orders/parse.hpp"

namespace {

using raekit::gen::Challenge;

raekit::gen::ChallengeSet detect(const std::string& file) {
  return raekit::gen::detect_challenges(
      raekit::orders::load_trial(std::string(RAEKIT_ARIAC_DIR) + "/" + file));
}

}  // namespace

TEST(Detect, AriacTrialsHoldWhatTheirCommentsSay) {
  // "Agility challenges: None ... Can be completed using a single arm."
  EXPECT_EQ(detect("ariac2019_final_01.yaml").to_string(), "none");
  // "Some parts must be flipped ... delivered to specific AGVs ... arms to hand off parts ...
  // retrieved from the conveyor": flipped pulleys, gears only in bin1 wanted on agv1, and
  // pulleys in bin6 (arm1) and on the belt.
  EXPECT_EQ(detect("ariac2019_qual_b_1.yaml").to_string(), "flipped, handoff, opposite-agvs");
  // "updated ... delivered to the opposite AGV ... gripper is faulty" plus a blackout.
  EXPECT_EQ(detect("ariac2019_qual_b_2.yaml").to_string(),
            "drops, blackout, update, opposite-agvs");
  // "insufficiently many non-faulty products".
  EXPECT_EQ(detect("ariac2019_sample_not_enough_products.yaml").to_string(), "faulty, too-few");
  // "interrupt ... A product must be flipped"; its disks come only on the belt, unwanted.
  EXPECT_EQ(detect("2019/qual_a_3.yaml").to_string(), "flipped, interruption");
  // "interrupted ... insufficient parts ... Faulty products ... arms to hand off parts". No
  // hand-off is forced in this cell: the gears only arm2 reaches in bin1 also come on the
  // belt, which both arms reach, and the shipments may go to either AGV.
  EXPECT_EQ(detect("2019/qual_b_3.yaml").to_string(), "faulty, interruption, too-few");
  // "updated ... Faulty parts should not be used", and too few: the update wants 4 gears, and
  // of bin1's 4 one is faulty (gear_part_2, ids 1..30 without random_seed).
  EXPECT_EQ(detect("2019/qual_a_1.yaml").to_string(), "faulty, update, too-few");
  // "Products must be picked up off the conveyor": the disk it wants is only on the belt.
  EXPECT_TRUE(detect("2019/qual_a_2.yaml").has(Challenge::BeltOnlyType));
  EXPECT_TRUE(detect("2019/qual_a_2.yaml").has(Challenge::Drops));
}

TEST(Detect, NamesRoundTrip) {
  for (Challenge c : raekit::gen::all_challenges())
    EXPECT_EQ(raekit::gen::parse_challenge(raekit::gen::challenge_name(c)), c);
  EXPECT_FALSE(raekit::gen::parse_challenge("juggling"));
  raekit::gen::ChallengeSet s;
  EXPECT_EQ(s.to_string(), "none");
  s.insert(Challenge::OppositeAgvs);
  s.insert(Challenge::Faulty);
  EXPECT_EQ(s.to_string(), "faulty, opposite-agvs");
  EXPECT_EQ(s.size(), 2);
  s.erase(Challenge::Faulty);
  EXPECT_EQ(s.items(), std::vector<Challenge>{Challenge::OppositeAgvs});
}
