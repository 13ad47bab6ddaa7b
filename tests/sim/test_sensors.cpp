#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "raekit/orders/trial.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/sensors.hpp"

using namespace raekit;
using namespace raekit::sim;

namespace {

PartState part(std::string name, std::string type, Eigen::Vector3d xyz, bool faulty = false,
               Eigen::Vector3d rpy = Eigen::Vector3d::Zero()) {
  PartState p;
  p.name = std::move(name);
  p.type = std::move(type);
  p.pose.xyz = xyz;
  p.pose.rpy = rpy;
  p.faulty = faulty;
  return p;
}

FrustumSensorSpec down_camera(const Eigen::Vector3d& at) {
  FrustumSensorSpec s;
  s.name = "cam";
  s.pose.xyz = at;
  s.pose.rpy = {0, M_PI / 2, 0};
  return s;
}

bool seen_by_some(const std::vector<LogicalCameraSpec>& cams, const Eigen::Vector3d& p) {
  for (const auto& c : cams)
    if (c.sees(p)) return true;
  return false;
}

}  // namespace

TEST(Frustum, ContainmentAlongXWithFovAndClipPlanes) {
  Frustum f;  // near 0.2, far 1.3, hfov 0.8, aspect 1
  f.aspect = 2.0;
  const double th = std::tan(0.4);
  EXPECT_TRUE(f.contains({1.0, 0.0, 0.0}));
  EXPECT_TRUE(f.contains({0.2, 0.0, 0.0}));     // on the near plane
  EXPECT_FALSE(f.contains({0.19, 0.0, 0.0}));   // before near
  EXPECT_FALSE(f.contains({1.31, 0.0, 0.0}));   // beyond far
  EXPECT_FALSE(f.contains({-1.0, 0.0, 0.0}));   // behind
  EXPECT_TRUE(f.contains({1.0, th - 1e-6, 0.0}));
  EXPECT_FALSE(f.contains({1.0, th + 1e-6, 0.0}));
  EXPECT_TRUE(f.contains({1.0, 0.0, th / 2 - 1e-6}));   // vertical span halved by aspect 2
  EXPECT_FALSE(f.contains({1.0, 0.0, th / 2 + 1e-6}));
  EXPECT_FALSE(f.contains({1.0, th * 0.9, th * 0.9}));  // corner outside in z
  // The pyramid widens with depth.
  EXPECT_FALSE(f.contains({0.5, 0.3, 0.0}));
  EXPECT_TRUE(f.contains({1.0, 0.3, 0.0}));
}

TEST(Frustum, ValidateRejectsBadValues) {
  Frustum f;
  EXPECT_NO_THROW(f.validate());
  f.far = 0.1;
  EXPECT_THROW(f.validate(), std::invalid_argument);
  f = Frustum{};
  f.hfov = 3.2;
  EXPECT_THROW(f.validate(), std::invalid_argument);
  f = Frustum{};
  f.aspect = 0;
  EXPECT_THROW(f.validate(), std::invalid_argument);
  FrustumSensorSpec s = down_camera({0, 0, 2});
  s.period = 0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  NoiseOptions n;
  n.pos_std = -1;
  EXPECT_THROW(n.validate(), std::invalid_argument);
}

TEST(Frustum, DownwardCameraSeesBelowNotAbove) {
  const auto s = down_camera({0, 0, 2});
  EXPECT_TRUE(s.sees({0, 0, 1}));
  EXPECT_TRUE(s.sees({0.3, -0.3, 1}));
  EXPECT_FALSE(s.sees({0, 0, 3}));    // above
  EXPECT_FALSE(s.sees({0, 0, 0.5}));  // beyond far (1.5 m down)
  EXPECT_FALSE(s.sees({1, 0, 1}));    // outside laterally
}

TEST(DefaultSensors, CoverEveryBinGridPointAndNotTheFarFloor) {
  const auto cams = default_cameras();
  ASSERT_EQ(cams.size(), 6u + 1u + 2u);
  for (int b = 1; b <= layout::kNumBins; ++b) {
    for (double dx = 0.05; dx <= 0.55 + 1e-9; dx += 0.05) {
      for (double dy = 0.05; dy <= 0.55 + 1e-9; dy += 0.05) {
        for (double dz : {0.0, 0.03}) {
          const Eigen::Vector3d p = layout::bin_corner(b) + Eigen::Vector3d(dx, dy, dz);
          EXPECT_TRUE(seen_by_some(cams, p)) << "bin" << b << " " << p.transpose();
        }
      }
    }
  }
  // The tray surfaces and the upstream belt.
  for (int a = 1; a <= layout::kNumAgvs; ++a) {
    for (double dx : {-0.24, 0.0, 0.24})
      for (double dy : {-0.34, 0.0, 0.34})
        EXPECT_TRUE(seen_by_some(cams, layout::tray_origin(a) + Eigen::Vector3d(dx, dy, 0.02)));
  }
  for (double dx : {-0.3, 0.0, 0.3})
    EXPECT_TRUE(seen_by_some(cams, {layout::kBeltX + dx, 3.0, layout::kBeltTopZ + 0.02}));
  // The floor, far from everything, and the floor under a bin (beyond far).
  EXPECT_FALSE(seen_by_some(cams, {5.0, 5.0, 0.0}));
  EXPECT_FALSE(seen_by_some(cams, {0.0, 0.0, 0.0}));
  EXPECT_FALSE(seen_by_some(cams, {layout::kBinX, layout::kBinY[0], 0.0}));
  for (const auto& c : cams) EXPECT_NO_THROW(c.validate());
}

TEST(DefaultSensors, QualitySensorsCoverTheirTrayOnly) {
  const auto qc = default_quality_sensors();
  ASSERT_EQ(qc.size(), 2u);
  EXPECT_TRUE(qc[0].sees(layout::tray_origin(1) + Eigen::Vector3d(0.2, 0.3, 0.02)));
  EXPECT_FALSE(qc[0].sees(layout::tray_origin(2)));
  EXPECT_TRUE(qc[1].sees(layout::tray_origin(2) + Eigen::Vector3d(-0.2, -0.3, 0.02)));
  EXPECT_FALSE(qc[1].sees(layout::bin_corner(1)));
}

TEST(GaussianRng, DeterministicBySeedAndPlausibleStatistics) {
  GaussianRng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.normal(), y = b.normal(), z = c.normal();
    EXPECT_EQ(x, y);
    differs |= x != z;
  }
  EXPECT_TRUE(differs);
  GaussianRng r(7);
  double s = 0, s2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double v = r.normal();
    s += v;
    s2 += v * v;
  }
  EXPECT_NEAR(s / n, 0.0, 0.03);
  EXPECT_NEAR(std::sqrt(s2 / n), 1.0, 0.03);
  EXPECT_NE(mix_seed(1, 0), mix_seed(1, 1));
  EXPECT_EQ(mix_seed(1, 5), mix_seed(1, 5));
}

TEST(LogicalCamera, ReportsTypeAndPoseInCameraFrameNotNames) {
  NoiseOptions none{0.0, 0.0};
  LogicalCamera cam(down_camera({0, 0, 2}), none, 1);
  const std::vector<PartState> parts = {part("gear_part_7", "gear_part", {0.1, -0.2, 1.0}),
                                        part("disk_part_1", "disk_part", {3, 3, 1.0})};
  auto r = cam.tick(0.0, parts);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, SensorKind::LogicalCamera);
  EXPECT_EQ(r->sensor, "cam");
  ASSERT_EQ(r->detections.size(), 1u);
  const auto& d = r->detections[0];
  EXPECT_EQ(d.type, "gear_part");
  EXPECT_EQ(d.type.find("_7"), std::string::npos);
  // Camera x = world -z, camera y = world y, camera z = world x.
  EXPECT_NEAR(d.pose.xyz.x(), 1.0, 1e-12);
  EXPECT_NEAR(d.pose.xyz.y(), -0.2, 1e-12);
  EXPECT_NEAR(d.pose.xyz.z(), 0.1, 1e-12);
  // The agent can go back to the world with the reported sensor pose.
  const Eigen::Vector3d w = r->sensor_pose.isometry() * d.pose.xyz;
  EXPECT_TRUE(w.isApprox(parts[0].pose.xyz, 1e-12));
  const Eigen::Matrix3d Rw = r->sensor_pose.rotation() * d.pose.rotation();
  EXPECT_TRUE(Rw.isApprox(Eigen::Matrix3d::Identity(), 1e-9));
  const Pose pw = to_world(*r, d);
  EXPECT_TRUE(pw.xyz.isApprox(parts[0].pose.xyz, 1e-12));
  EXPECT_TRUE(pw.rotation().isApprox(Eigen::Matrix3d::Identity(), 1e-9));
}

TEST(LogicalCamera, ToWorldRecoversARotatedPartWithoutNoise) {
  auto spec = down_camera({0.2, -0.1, 1.9});
  spec.pose.rpy = {0.1, M_PI / 2 - 0.1, 0.3};  // not exactly straight down
  LogicalCamera cam(spec, NoiseOptions{0.0, 0.0}, 1);
  const PartState p = part("a", "gasket_part", {0.25, -0.05, 0.9}, false, {0.2, -0.3, 1.2});
  auto r = cam.tick(0.0, {p});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->detections.size(), 1u);
  const Pose w = to_world(*r, r->detections[0]);
  EXPECT_TRUE(w.xyz.isApprox(p.pose.xyz, 1e-9));
  EXPECT_TRUE(w.rotation().isApprox(p.pose.rotation(), 1e-9));
}

TEST(LogicalCamera, ReportsAtTenHzFromSimTime) {
  LogicalCamera cam(down_camera({0, 0, 2}), NoiseOptions{}, 1);
  const std::vector<PartState> parts = {part("a", "gear_part", {0, 0, 1})};
  int reports = 0;
  std::vector<double> times;
  double t = 0.0;
  for (int i = 0; i < 500; ++i, t += 0.002) {  // 1 s of 2 ms steps
    if (auto r = cam.tick(t, parts)) {
      ++reports;
      times.push_back(r->time);
    }
  }
  EXPECT_EQ(reports, 10);
  ASSERT_GE(times.size(), 2u);
  EXPECT_NEAR(times[1] - times[0], 0.1, 0.0021);
  // A slower period.
  auto spec = down_camera({0, 0, 2});
  spec.period = 0.5;
  LogicalCamera slow(spec, NoiseOptions{}, 1);
  int n = 0;
  for (int i = 0; i < 100; ++i)
    if (slow.tick(i * 0.02, parts)) ++n;
  EXPECT_EQ(n, 4);  // t in [0, 2): periods 0, 1, 2, 3
}

TEST(LogicalCamera, NoiseStatisticsMatchSettings) {
  NoiseOptions noise{0.001, 0.01};
  LogicalCamera cam(down_camera({0, 0, 2}), noise, 99);
  const PartState p = part("a", "pulley_part", {0.05, 0.1, 1.0}, false, {0.1, -0.2, 0.3});
  const Eigen::Isometry3d truth = cam.spec().pose.isometry().inverse() * p.pose.isometry();
  const int n = 2000;
  Eigen::Vector3d sp = Eigen::Vector3d::Zero(), sp2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d sr = Eigen::Vector3d::Zero(), sr2 = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    auto r = cam.tick(i * 0.1, {p});
    ASSERT_TRUE(r);
    ASSERT_EQ(r->detections.size(), 1u);
    const auto& d = r->detections[0];
    const Eigen::Vector3d e = d.pose.xyz - truth.translation();
    const Eigen::AngleAxisd aa(truth.linear().transpose() * d.pose.rotation());
    const Eigen::Vector3d w = aa.angle() * aa.axis();
    sp += e;
    sp2 += e.cwiseProduct(e);
    sr += w;
    sr2 += w.cwiseProduct(w);
  }
  for (int k = 0; k < 3; ++k) {
    const double mp = sp[k] / n, mr = sr[k] / n;
    const double stdp = std::sqrt(sp2[k] / n - mp * mp), stdr = std::sqrt(sr2[k] / n - mr * mr);
    EXPECT_NEAR(mp, 0.0, 0.2 * noise.pos_std) << k;
    EXPECT_NEAR(mr, 0.0, 0.2 * noise.rot_std) << k;
    EXPECT_NEAR(stdp, noise.pos_std, 0.2 * noise.pos_std) << k;
    EXPECT_NEAR(stdr, noise.rot_std, 0.2 * noise.rot_std) << k;
  }
}

TEST(LogicalCamera, DeterministicBySeed) {
  const std::vector<PartState> parts = {part("a", "gear_part", {0, 0, 1}),
                                        part("b", "disk_part", {0.1, 0.1, 1})};
  LogicalCamera a(down_camera({0, 0, 2}), NoiseOptions{}, 5);
  LogicalCamera b(down_camera({0, 0, 2}), NoiseOptions{}, 5);
  LogicalCamera c(down_camera({0, 0, 2}), NoiseOptions{}, 6);
  for (int i = 0; i < 20; ++i) {
    auto ra = a.tick(i * 0.1, parts), rb = b.tick(i * 0.1, parts), rc = c.tick(i * 0.1, parts);
    ASSERT_TRUE(ra && rb && rc);
    ASSERT_EQ(ra->detections.size(), 2u);
    for (size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(ra->detections[k].pose.xyz, rb->detections[k].pose.xyz);
      EXPECT_EQ(ra->detections[k].pose.rpy, rb->detections[k].pose.rpy);
      EXPECT_NE(ra->detections[k].pose.xyz, rc->detections[k].pose.xyz);
    }
  }
}

TEST(LogicalCamera, OrderOfDetectionsDoesNotFollowGroundTruthOrder) {
  NoiseOptions none{0.0, 0.0};
  LogicalCamera cam(down_camera({0, 0, 2}), none, 1);
  std::vector<PartState> parts = {part("z", "gear_part", {0.1, 0, 1}),
                                  part("y", "disk_part", {0, 0, 1}),
                                  part("x", "gear_part", {-0.1, 0, 1})};
  auto r1 = cam.tick(0.0, parts);
  std::reverse(parts.begin(), parts.end());
  auto r2 = cam.tick(0.1, parts);
  ASSERT_TRUE(r1 && r2);
  ASSERT_EQ(r1->detections.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(r1->detections[k].type, r2->detections[k].type);
    EXPECT_EQ(r1->detections[k].pose.xyz, r2->detections[k].pose.xyz);
  }
  EXPECT_EQ(r1->detections[0].type, "disk_part");
}

TEST(QualityControlSensor, ReportsOnlyFaultyPartsWithoutType) {
  QualityControlSensor qc(down_camera({0, 0, 2}), NoiseOptions{0.0, 0.0}, 3);
  const std::vector<PartState> parts = {part("g1", "gear_part", {0, 0, 1}, false),
                                        part("g2", "gear_part", {0.1, 0.1, 1}, true),
                                        part("g3", "gear_part", {5, 5, 1}, true)};  // not in view
  auto r = qc.tick(0.0, parts);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, SensorKind::QualityControl);
  ASSERT_EQ(r->detections.size(), 1u);
  EXPECT_EQ(r->detections[0].type, "");
  const Eigen::Vector3d w = r->sensor_pose.isometry() * r->detections[0].pose.xyz;
  EXPECT_TRUE(w.isApprox(parts[1].pose.xyz, 1e-12));
  // No faulty part in view: an empty report.
  auto r2 = qc.tick(0.1, {parts[0]});
  ASSERT_TRUE(r2);
  EXPECT_TRUE(r2->detections.empty());
}

TEST(BreakBeam, ReportsEnterAndLeaveTransitionsWithTime) {
  BreakBeam beam(default_break_beams().at(0));
  const double y0 = beam.spec().y;
  int reports = 0;
  std::vector<std::pair<double, bool>> events;
  // A part moving toward -y on the belt at 0.2 m/s, from y0 + 0.2 to y0 - 0.2.
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * 0.002;
    const double y = y0 + 0.2 - 0.2 * t;
    auto r = beam.tick(t, {part("p", "gear_part", {layout::kBeltX, y, layout::kBeltTopZ + 0.02})});
    if (r) {
      ++reports;
      EXPECT_EQ(r->kind, SensorKind::BreakBeam);
      EXPECT_TRUE(r->detections.empty());
      events.emplace_back(r->time, r->object_detected);
    }
  }
  ASSERT_EQ(reports, 2);
  EXPECT_TRUE(events[0].second);
  EXPECT_FALSE(events[1].second);
  const double hw = beam.spec().half_width;
  EXPECT_NEAR(events[0].first, (0.2 - hw) / 0.2, 0.003);
  EXPECT_NEAR(events[1].first, (0.2 + hw) / 0.2, 0.003);
  // A part beside the belt never breaks it.
  BreakBeam b2(default_break_beams().at(0));
  EXPECT_FALSE(b2.tick(0.0, {part("p", "gear_part", {0.0, y0, layout::kBeltTopZ})}));
}

TEST(SensorSuite, BlackoutReturnsNothingAndBeamResyncsAfter) {
  SensorSuiteOptions o;
  o.seed = 11;
  SensorSuite suite(o);
  const double y0 = suite.beams().at(0).spec().y;
  const std::vector<PartState> on_bin = {
      part("a", "gasket_part", layout::bin_corner(3) + Eigen::Vector3d(0.1, 0.1, 0.01))};
  auto r0 = suite.tick(0.0, on_bin, false);
  // 9 cameras + 2 QC sensors report at t = 0; no beam change.
  EXPECT_EQ(r0.size(), 11u);
  int seen = 0;
  for (const auto& r : r0) {
    if (r.kind == SensorKind::LogicalCamera && !r.detections.empty()) {
      ++seen;
      EXPECT_EQ(r.sensor, "logical_camera_bin3");
      EXPECT_EQ(r.detections[0].type, "gasket_part");
    }
  }
  EXPECT_EQ(seen, 1);
  // During the blackout: nothing, even across periods and with a part in the beam.
  auto in_beam = on_bin;
  in_beam.push_back(part("b", "gear_part", {layout::kBeltX, y0, layout::kBeltTopZ + 0.02}));
  for (double t = 0.1; t < 1.0; t += 0.05) EXPECT_TRUE(suite.tick(t, in_beam, true).empty());
  // After: the periodic sensors report again and the beam reports its new state.
  auto r1 = suite.tick(1.0, in_beam, false);
  EXPECT_EQ(r1.size(), 12u);
  ASSERT_FALSE(r1.empty());
  EXPECT_EQ(r1.back().kind, SensorKind::BreakBeam);
  EXPECT_TRUE(r1.back().object_detected);
  EXPECT_TRUE(suite.tick(1.01, in_beam, false).empty());  // same period, no beam change
}

TEST(SensorSuite, FromSettingsAndValidation) {
  orders::ExperimentSettings s;
  s.sensor_pos_noise = 0.004;
  s.sensor_rot_noise = 0.0;
  const auto o = SensorSuiteOptions::from_settings(s, 3);
  EXPECT_EQ(o.noise.pos_std, 0.004);
  EXPECT_EQ(o.noise.rot_std, 0.0);
  EXPECT_EQ(o.seed, 3u);
  EXPECT_NO_THROW(o.validate());
  auto dup = o;
  dup.cameras.push_back(dup.cameras.front());
  EXPECT_THROW(dup.validate(), std::invalid_argument);
  EXPECT_THROW(SensorSuite{dup}, std::invalid_argument);
  // Same seed, same reports; the suite is deterministic end to end.
  SensorSuite a(o), b(o);
  const std::vector<PartState> parts = {
      part("a", "disk_part", layout::tray_origin(1) + Eigen::Vector3d(0.1, 0, 0.02))};
  const auto ra = a.tick(0.0, parts, false), rb = b.tick(0.0, parts, false);
  ASSERT_EQ(ra.size(), rb.size());
  for (size_t i = 0; i < ra.size(); ++i) {
    ASSERT_EQ(ra[i].detections.size(), rb[i].detections.size());
    for (size_t k = 0; k < ra[i].detections.size(); ++k)
      EXPECT_EQ(ra[i].detections[k].pose.xyz, rb[i].detections[k].pose.xyz);
  }
}
