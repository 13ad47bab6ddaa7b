#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "raekit/render/image.hpp"
#include "raekit/render/renderer.hpp"
#include "raekit/render/video.hpp"
#include "raekit/sim/mujoco.hpp"
#include "render/scene.hpp"

using namespace raekit::render;
namespace fs = std::filesystem;

namespace {

// A fresh empty directory per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            (std::string("raekit_render_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  [[nodiscard]] const fs::path& path() const { return path_; }
  [[nodiscard]] std::vector<std::string> entries() const {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(path_)) v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  }

 private:
  fs::path path_;
};

Image gradient(int w, int h) {
  Image img{w, h, std::vector<uint8_t>(static_cast<size_t>(w) * h * 3)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = (static_cast<size_t>(y) * w + x) * 3;
      img.rgb[i] = static_cast<uint8_t>(x * 255 / std::max(1, w - 1));
      img.rgb[i + 1] = static_cast<uint8_t>(y * 255 / std::max(1, h - 1));
      img.rgb[i + 2] = static_cast<uint8_t>((x * 7 + y * 13) & 0xff);
    }
  return img;
}

std::string run(const std::string& cmd) {
  std::string out;
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  ::pclose(p);
  return out;
}

nlohmann::json ffprobe(const fs::path& file) {
  const std::string out = run(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -show_entries format=duration -of json '" +
      file.string() + "'");
  return nlohmann::json::parse(out);
}

}  // namespace

TEST(Png, RoundTripKeepsSizeAndPixelsAndLeavesNoTemporary) {
  TempDir dir;
  const Image img = gradient(37, 21);  // odd sizes on purpose
  const auto file = dir.path() / "a.png";
  write_png(file.string(), img);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.png"});
  const Image back = read_png(file.string());
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 21);
  EXPECT_EQ(back.rgb, img.rgb);
  // Overwrite in place: still one file, new content.
  const Image other = gradient(8, 8);
  write_png(file.string(), other);
  EXPECT_EQ(read_png(file.string()).rgb, other.rgb);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.png"});
}

TEST(Png, RenderedFrameRoundTrips) {
  TempDir dir;
  auto model = raekit::sim::compile_mjcf(test::kSceneXml);
  auto d = raekit::sim::make_data(model.get());
  RenderOptions opt;
  opt.width = 160;
  opt.height = 120;
  Renderer r(model.get(), opt);
  const Image img = r.render(d.get(), "top");
  write_png((dir.path() / "f.png").string(), img);
  const Image back = read_png((dir.path() / "f.png").string());
  EXPECT_EQ(back.width, 160);
  EXPECT_EQ(back.height, 120);
  EXPECT_EQ(back.rgb, img.rgb);
}

TEST(Png, BadInputThrows) {
  TempDir dir;
  EXPECT_THROW((void)read_png((dir.path() / "missing.png").string()), std::runtime_error);
  EXPECT_THROW((void)decode_png("definitely not a png"), std::runtime_error);
  std::string truncated = encode_png(gradient(16, 16));
  truncated.resize(truncated.size() / 2);
  EXPECT_THROW((void)decode_png(truncated), std::runtime_error);
  Image bad{4, 4, std::vector<uint8_t>(5)};
  EXPECT_THROW((void)encode_png(bad), std::invalid_argument);
  EXPECT_THROW(write_png((dir.path() / "no" / "such" / "dir.png").string(), gradient(2, 2)),
               std::runtime_error);
}

TEST(Video, CheckFfmpegFindsItOrNamesThePackage) {
  EXPECT_NO_THROW(check_ffmpeg());
  try {
    check_ffmpeg("raekit-no-such-ffmpeg");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("`ffmpeg`"), std::string::npos) << e.what();
  }
  VideoOptions o;
  o.ffmpeg = "/nonexistent/ffmpeg";
  TempDir dir;
  EXPECT_THROW(VideoWriter((dir.path() / "v.mp4").string(), 64, 48, o), std::runtime_error);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Video, OptionsValidate) {
  VideoOptions o;
  EXPECT_NO_THROW(o.validate());
  o.fps = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.crf = 60;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.preset = "fast; rm -rf /";
  EXPECT_THROW(o.validate(), std::invalid_argument);
  EXPECT_EQ(even_up(5), 6);
  EXPECT_EQ(even_up(6), 6);
}

TEST(Video, RenderedFramesDecodeWithTheExpectedCountAndDuration) {
  TempDir dir;
  auto model = raekit::sim::compile_mjcf(test::kSceneXml);
  auto d = raekit::sim::make_data(model.get());
  RenderOptions opt;
  opt.width = 160;
  opt.height = 120;
  Renderer r(model.get(), opt);
  const auto file = dir.path() / "run.mp4";
  VideoOptions vo;
  vo.fps = 10;
  VideoWriter v(file.string(), 160, 120, vo);
  for (int i = 0; i < 20; ++i) {
    for (int k = 0; k < 10; ++k) mj_step(model.get(), d.get());
    Overlay ov;
    ov.top_left = {{"frame", std::to_string(i)}};
    v.write(r.render(d.get(), "free:overview", &ov));
  }
  EXPECT_FALSE(fs::exists(file)) << "target must not exist before close()";
  v.close();
  EXPECT_EQ(v.frames(), 20);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"run.mp4"});
  const auto j = ffprobe(file);
  ASSERT_EQ(j["streams"].size(), 1u) << j.dump();
  EXPECT_EQ(j["streams"][0]["nb_read_frames"], "20");
  EXPECT_EQ(j["streams"][0]["width"], 160);
  EXPECT_EQ(j["streams"][0]["height"], 120);
  EXPECT_NEAR(std::stod(j["format"]["duration"].get<std::string>()), 2.0, 0.05);
  EXPECT_NO_THROW(v.close());  // idempotent
}

TEST(Video, OddSizeIsPaddedToEven) {
  TempDir dir;
  const auto file = dir.path() / "odd.mp4";
  VideoWriter v(file.string(), 37, 21);
  for (int i = 0; i < 3; ++i) v.write(gradient(37, 21));
  EXPECT_THROW(v.write(gradient(38, 21)), std::invalid_argument);
  v.close();
  const auto j = ffprobe(file);
  EXPECT_EQ(j["streams"][0]["nb_read_frames"], "3");
  EXPECT_EQ(j["streams"][0]["width"], 38);
  EXPECT_EQ(j["streams"][0]["height"], 22);
}

TEST(Video, FfmpegFailureIsReportedAndLeavesNothing) {
  TempDir dir;
  VideoOptions o;
  o.preset = "bogus";  // passes our check, x264 rejects it
  bool threw = false;
  {
    VideoWriter v((dir.path() / "bad.mp4").string(), 64, 48, o);
    try {
      for (int i = 0; i < 200; ++i) v.write(gradient(64, 48));  // may hit the dead pipe
      v.close();
    } catch (const std::runtime_error& e) {
      threw = true;
      EXPECT_NE(std::string(e.what()).find("bad.mp4"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bogus"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(v.is_open());
  }
  EXPECT_TRUE(threw);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Video, AbandonedWriterLeavesNothing) {
  TempDir dir;
  {
    VideoWriter v((dir.path() / "abandoned.mp4").string(), 64, 48);
    v.write(gradient(64, 48));
  }  // destroyed without close()
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Video, ZeroFramesIsAnError) {
  TempDir dir;
  VideoWriter v((dir.path() / "empty.mp4").string(), 64, 48);
  EXPECT_THROW(v.close(), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir.path() / "empty.mp4"));
}
