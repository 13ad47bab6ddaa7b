#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "raekit/common/atomic_file.hpp"
#include "raekit/common/error.hpp"
#include "raekit/common/pose.hpp"

using namespace raekit;

TEST(Pose, RpyRoundTrip) {
  for (double r : {-2.0, 0.0, 0.3})
    for (double p : {-1.2, 0.0, 0.7})
      for (double y : {-3.0, 0.0, 2.1}) {
        Pose a;
        a.rpy = {r, p, y};
        const Eigen::Vector3d back = rpy_from_rotation(a.rotation());
        Pose b;
        b.rpy = back;
        EXPECT_TRUE(a.rotation().isApprox(b.rotation(), 1e-9));
        EXPECT_NEAR(back.x(), r, 1e-9);
        EXPECT_NEAR(back.y(), p, 1e-9);
        EXPECT_NEAR(back.z(), y, 1e-9);
      }
}

TEST(Pose, YawOnlyRotatesXIntoY) {
  Pose a;
  a.rpy = {0, 0, M_PI / 2};
  const Eigen::Vector3d v = a.rotation() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(v.y(), 1.0, 1e-12);
}

TEST(Pose, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(-M_PI / 2 - 2 * M_PI), -M_PI / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(0.1), 0.1, 1e-12);
}

TEST(InputError, FormatsFileAndLine) {
  EXPECT_STREQ(InputError("a.yaml", 3, "bad").what(), "a.yaml:3: bad");
  EXPECT_STREQ(InputError("a.yaml", 0, "missing").what(), "a.yaml: missing");
}

TEST(AtomicFile, ReplacesAndAppends) {
  const auto dir = std::filesystem::temp_directory_path() / "raekit_atomic_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / "x.json", "one");
  write_file_atomic(dir / "x.json", "two");
  std::ifstream in(dir / "x.json");
  std::string s((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(s, "two");
  append_line_durable(dir / "r.jsonl", "a");
  append_line_durable(dir / "r.jsonl", "b");
  std::ifstream in2(dir / "r.jsonl");
  std::string s2((std::istreambuf_iterator<char>(in2)), {});
  EXPECT_EQ(s2, "a\nb\n");
  int n = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) (void)e, ++n;
  EXPECT_EQ(n, 2);  // no temporaries left behind
  EXPECT_THROW(write_file_atomic(dir / "nodir" / "x", "z"), std::runtime_error);
}
