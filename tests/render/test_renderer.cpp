#include <gtest/gtest.h>

#include <cstddef>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

#include "raekit/render/renderer.hpp"
#include "raekit/sim/mujoco.hpp"
#include "render/scene.hpp"

using namespace raekit::render;
using raekit::sim::compile_mjcf;
using raekit::sim::make_data;

namespace {

double variance(const Image& img) {
  double sum = 0, sum2 = 0;
  for (uint8_t v : img.rgb) {
    sum += v;
    sum2 += static_cast<double>(v) * v;
  }
  const double n = static_cast<double>(img.rgb.size());
  return sum2 / n - (sum / n) * (sum / n);
}

// Number of differing bytes inside the rectangle [x0,x1) x [y0,y1).
size_t diff_in(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
  size_t n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (a.pixel(x, y) != b.pixel(x, y)) ++n;
  return n;
}

class Render : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = compile_mjcf(test::kSceneXml, "render_test.xml"); }
  static void TearDownTestSuite() { model_.reset(); }
  static raekit::sim::ModelPtr model_;
};
raekit::sim::ModelPtr Render::model_;

}  // namespace

TEST_F(Render, FrameHasRequestedSizeIsNotBlankAndShowsTheRedBox) {
  RenderOptions opt;
  opt.width = 320;
  opt.height = 240;
  Renderer r(model_.get(), opt);
  auto d = make_data(model_.get());
  const Image img = r.render(d.get(), "top");
  ASSERT_TRUE(img.valid());
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 240);
  EXPECT_GT(variance(img), 100.0);
  const auto c = img.pixel(160, 120);  // the camera looks straight down at the red box
  EXPECT_GT(c[0], 100);
  EXPECT_GT(c[0], 2 * c[1]);
  EXPECT_GT(c[0], 2 * c[2]);
  // The green box (+x) is right of centre, the blue one (-x, +y) left and, rows being top-down
  // with the camera's up = +y, above centre.
  bool green_right = false, blue_upper_left = false;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) {
      const auto p = img.pixel(x, y);
      if (p[1] > 100 && p[1] > 2 * p[0] && p[1] > 2 * p[2] && x > 200) green_right = true;
      if (p[2] > 100 && p[2] > 2 * p[0] && p[2] > 2 * p[1] && x < 120 && y < 120)
        blue_upper_left = true;
    }
  EXPECT_TRUE(green_right);
  EXPECT_TRUE(blue_upper_left);
  EXPECT_FALSE(r.last_scene_full());
}

TEST_F(Render, FreeCameraPresetsRenderTheScene) {
  RenderOptions opt;
  opt.width = 160;
  opt.height = 120;
  Renderer r(model_.get(), opt);
  auto d = make_data(model_.get());
  std::vector<Image> imgs;
  for (const auto& p : free_camera_presets()) {
    imgs.push_back(r.render(d.get(), p.name));
    EXPECT_EQ(imgs.back().width, 160);
    EXPECT_GT(variance(imgs.back()), 50.0) << p.name;
  }
  ASSERT_GE(imgs.size(), 2u);
  EXPECT_NE(imgs[0].rgb, imgs[1].rgb);  // different presets, different views
}

TEST_F(Render, CameraNamesListsModelCamerasThenPresets) {
  const auto names = camera_names(model_.get());
  ASSERT_GE(names.size(), 3u);
  EXPECT_EQ(names[0], "top");
  EXPECT_EQ(names[1], "side");
  EXPECT_EQ(names[2], "free:overview");
}

TEST_F(Render, UnknownCameraThrowsListingTheNames) {
  RenderOptions opt;
  opt.width = 64;
  opt.height = 48;
  Renderer r(model_.get(), opt);
  auto d = make_data(model_.get());
  try {
    (void)r.render(d.get(), "nope");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("nope"), std::string::npos) << what;
    EXPECT_NE(what.find("top"), std::string::npos) << what;
    EXPECT_NE(what.find("side"), std::string::npos) << what;
    EXPECT_NE(what.find("free:overview"), std::string::npos) << what;
  }
  EXPECT_THROW((void)r.render(d.get(), "free:nope"), std::invalid_argument);
}

TEST_F(Render, SizeLargerThanTheOffscreenBufferIsAConfigurationError) {
  RenderOptions opt;
  opt.width = 1024;  // model: offwidth 800
  opt.height = 480;
  try {
    Renderer r(model_.get(), opt);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("offwidth"), std::string::npos) << what;
    EXPECT_NE(what.find("1024x480"), std::string::npos) << what;
  }
  opt.width = 800;
  opt.height = 600;  // exactly the buffer: fine
  Renderer ok(model_.get(), opt);
  auto d = make_data(model_.get());
  EXPECT_EQ(ok.render(d.get(), "top").height, 600);
}

TEST(RenderOptionsTest, ValidateRejectsBadValues) {
  RenderOptions o;
  EXPECT_NO_THROW(o.validate());
  o.width = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.font_scale = 123;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.max_geom = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

TEST_F(Render, OverlayChangesPixelsOnlyInItsCorner) {
  RenderOptions opt;
  opt.width = 320;
  opt.height = 240;
  Renderer r(model_.get(), opt);
  auto d = make_data(model_.get());
  const Image plain = r.render(d.get(), "top");
  Overlay ov;
  ov.top_left = {{"time", "1.25 s"}, {"score", "3"}};
  const Image tl = r.render(d.get(), "top", &ov);
  EXPECT_GT(diff_in(plain, tl, 0, 0, 100, 60), 50u);        // text in the top-left corner
  EXPECT_EQ(diff_in(plain, tl, 160, 120, 320, 240), 0u);    // bottom-right untouched
  Overlay br;
  br.bottom_right = {{"arm1", "pick"}};
  const Image b = r.render(d.get(), "top", &br);
  EXPECT_GT(diff_in(plain, b, 220, 200, 320, 240), 20u);
  EXPECT_EQ(diff_in(plain, b, 0, 0, 160, 120), 0u);
  const Overlay empty;
  EXPECT_TRUE(empty.empty());
  EXPECT_EQ(r.render(d.get(), "top", &empty).rgb, plain.rgb);
}

TEST_F(Render, RenderingTwiceGivesIdenticalPixels) {
  RenderOptions opt;
  opt.width = 200;
  opt.height = 150;
  Renderer r(model_.get(), opt);
  auto d = make_data(model_.get());
  const Image a = r.render(d.get(), "free:overview");
  const Image b = r.render(d.get(), "free:overview");
  EXPECT_EQ(a.rgb, b.rgb);
  // A second renderer on the same thread gives the same picture too.
  Renderer r2(model_.get(), opt);
  EXPECT_EQ(r2.render(d.get(), "free:overview").rgb, a.rgb);
  EXPECT_EQ(r.render(d.get(), "free:overview").rgb, a.rgb);  // back to the first context
}

TEST_F(Render, RenderingNeverChangesResults) {
  const mjModel* m = model_.get();
  auto d = make_data(m);
  for (int i = 0; i < 50; ++i) mj_step(m, d.get());  // the box is falling: non-trivial state
  auto ref = raekit::sim::copy_data(m, d.get());

  // Bytes of the info header (sizes, stack pointer, warnings, timers, time) and of the arena.
  const size_t header = offsetof(mjData, buffer);
  std::vector<unsigned char> head_before(header), buf_before(static_cast<size_t>(d->nbuffer));
  std::memcpy(head_before.data(), d.get(), header);
  std::memcpy(buf_before.data(), d->buffer, buf_before.size());
  const std::vector<mjtNum> qpos(d->qpos, d->qpos + m->nq), qvel(d->qvel, d->qvel + m->nv);
  const mjtNum time = d->time;

  RenderOptions opt;
  opt.width = 160;
  opt.height = 120;
  Renderer r(m, opt);
  Overlay ov;
  ov.top_left = {{"t", "x"}};
  for (const auto& cam : camera_names(m)) (void)r.render(d.get(), cam, &ov);

  EXPECT_EQ(d->time, time);
  EXPECT_EQ(std::vector<mjtNum>(d->qpos, d->qpos + m->nq), qpos);
  EXPECT_EQ(std::vector<mjtNum>(d->qvel, d->qvel + m->nv), qvel);
  EXPECT_EQ(std::memcmp(head_before.data(), d.get(), header), 0) << "info header changed";
  EXPECT_EQ(std::memcmp(buf_before.data(), d->buffer, buf_before.size()), 0) << "arena changed";

  for (int i = 0; i < 20; ++i) {
    mj_step(m, d.get());
    mj_step(m, ref.get());
  }
  EXPECT_EQ(d->time, ref->time);
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(d->qpos[i], ref->qpos[i]) << i;
  for (int i = 0; i < m->nv; ++i) EXPECT_EQ(d->qvel[i], ref->qvel[i]) << i;
}

TEST_F(Render, RenderFromAnotherThreadThrows) {
  RenderOptions opt;
  opt.width = 64;
  opt.height = 48;
  Renderer r(model_.get(), opt);
  auto d = make_data(model_.get());
  bool threw_logic = false;
  std::thread t([&] {
    try {
      (void)r.render(d.get(), "top");
    } catch (const std::logic_error& e) {
      threw_logic = std::string(e.what()).find("thread") != std::string::npos;
    }
  });
  t.join();
  EXPECT_TRUE(threw_logic);
  EXPECT_EQ(r.render(d.get(), "top").width, 64);  // still fine on the owner thread
}

TEST_F(Render, RendererOnAWorkerThreadWorks) {
  Image img;
  std::thread t([&] {
    RenderOptions opt;
    opt.width = 64;
    opt.height = 48;
    Renderer r(model_.get(), opt);
    auto d = make_data(model_.get());
    img = r.render(d.get(), "top");
  });
  t.join();
  EXPECT_TRUE(img.valid());
  EXPECT_GT(img.pixel(32, 24)[0], 100);
}

TEST_F(Render, QualityOverridesStillRenderTheScene) {
  RenderOptions opt;
  opt.width = 160;
  opt.height = 120;
  opt.shadow_size = 512;
  opt.samples = 0;
  Renderer r(model_.get(), opt);
  auto d = make_data(model_.get());
  const Image img = r.render(d.get(), "top");
  EXPECT_GT(img.pixel(80, 60)[0], 100);
  EXPECT_EQ(model_->vis.quality.shadowsize, 4096);  // the shared model is untouched
  RenderOptions bad;
  bad.samples = 99;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = {};
  bad.shadow_size = -1;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST_F(Render, SceneBoundsCoverTheVisibleGeomsAndIgnoreThePlane) {
  // Boxes span x [-1.2, 1.2], y [-0.3, 0.9], z [0, 1.1]; the 6x6 floor must not count.
  const SceneBounds b = scene_bounds(model_.get());
  EXPECT_NEAR(b.center[0], 0.0, 1e-9);
  EXPECT_NEAR(b.center[1], 0.3, 1e-9);
  EXPECT_NEAR(b.center[2], 0.55, 1e-9);
  EXPECT_NEAR(b.radius, 0.5 * std::sqrt(2.4 * 2.4 + 1.2 * 1.2 + 1.1 * 1.1), 1e-9);
  // A model with only a plane falls back to MuJoCo's statistics.
  auto plane = compile_mjcf("<mujoco><worldbody><geom type='plane' size='1 1 .1'/></worldbody>"
                            "</mujoco>");
  const SceneBounds p = scene_bounds(plane.get());
  EXPECT_NEAR(p.radius, 0.5 * plane->stat.extent, 1e-12);
}
