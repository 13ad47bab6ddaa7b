#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "raekit/common/error.hpp"
#include "raekit/orders/parse.hpp"
#include "raekit/render/image.hpp"
#include "raekit/render/recorder.hpp"
#include "raekit/sim/mujoco.hpp"
#include "raekit/sim/scene.hpp"
#include "raekit/sim/world.hpp"
#include "render/scene.hpp"

using namespace raekit::render;
namespace fs = std::filesystem;

namespace {

/// A fresh path per test (not created), removed afterwards.
class TempPath {
 public:
  TempPath() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / (std::string("raekit_rec_") + info->name() + "_" +
                                         std::to_string(::getpid()));
    fs::remove_all(path_);
  }
  ~TempPath() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> v;
  if (!fs::exists(dir)) return v;
  for (const auto& e : fs::directory_iterator(dir)) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

std::vector<std::string> numbered_frames(long n) {
  std::vector<std::string> v;
  for (long i = 0; i < n; ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "frame_%06ld.png", i);
    v.emplace_back(buf);
  }
  return v;
}

const raekit::sim::ModelPtr& test_model() {
  static const auto m = raekit::sim::compile_mjcf(test::kSceneXml);
  return m;
}

/// Steps `d` for `seconds` with `period` per tick (a multiple of the timestep), calling the
/// recorder after each tick (and once at t=0 when `at_start`).
void run(RunRecorder& rec, mjData* d, double seconds, double period, bool at_start = false) {
  const mjModel* m = test_model().get();
  const int sub = static_cast<int>(std::lround(period / m->opt.timestep));
  const int ticks = static_cast<int>(std::lround(seconds / period));
  if (at_start) (void)rec.on_tick(d, d->time);
  for (int t = 0; t < ticks; ++t) {
    for (int s = 0; s < sub; ++s) mj_step(m, d);
    (void)rec.on_tick(d, d->time, {.arm1 = "pick", .arm2 = "idle", .score = "3/8"});
  }
}

std::string shell(const std::string& cmd) {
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
  return nlohmann::json::parse(shell(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height,codec_name,pix_fmt -show_entries format=duration -of "
      "json '" +
      file.string() + "'"));
}

RecorderOptions small(const fs::path& frames, const std::string& camera = "top") {
  RecorderOptions o;
  o.frames_dir = frames.string();
  o.camera = camera;
  o.width = 96;
  o.height = 72;
  o.fps = 5;
  return o;
}

}  // namespace

TEST(RecorderOptions, ValidateAndParseSize) {
  RecorderOptions o;
  EXPECT_FALSE(o.enabled());
  EXPECT_NO_THROW(o.validate());
  EXPECT_FALSE(o.render.shadows);
  EXPECT_EQ(o.render.samples, 0);
  o.frames_dir = "x";
  EXPECT_TRUE(o.enabled());
  o = {};
  o.video_path = "x.mp4";
  EXPECT_TRUE(o.enabled());
  o.fps = 2.5;  // a video needs a whole fps
  EXPECT_THROW(o.validate(), raekit::InputError);
  o.video_path.clear();
  EXPECT_NO_THROW(o.validate());  // PNGs at 2.5 fps are fine
  for (double bad : {0.0, -1.0, 1000.0}) {
    o.fps = bad;
    EXPECT_THROW(o.validate(), raekit::InputError) << bad;
  }
  o = {};
  o.width = 8;
  EXPECT_THROW(o.validate(), raekit::InputError);
  o = {};
  o.video.crf = 99;
  EXPECT_THROW(o.validate(), raekit::InputError);

  EXPECT_EQ(parse_size("1280x720"), std::make_pair(1280, 720));
  EXPECT_EQ(parse_size("64X48"), std::make_pair(64, 48));
  for (const char* bad : {"", "640", "640x", "x480", "640x480x", "640*480", "8x8", "99999x10"})
    EXPECT_THROW((void)parse_size(bad), raekit::InputError) << bad;
}

TEST(RecorderOverlay, Contents) {
  const Overlay ov = make_overlay(12.345, {.arm1 = "pick(gear)", .score = "4/12"});
  ASSERT_EQ(ov.top_left.size(), 1u);
  EXPECT_EQ(ov.top_left[0].second, "12.35 s");
  ASSERT_EQ(ov.top_right.size(), 1u);  // arm2 and status empty: not drawn
  EXPECT_EQ(ov.top_right[0], std::make_pair(std::string("arm1"), std::string("pick(gear)")));
  ASSERT_EQ(ov.bottom_left.size(), 1u);
  EXPECT_EQ(ov.bottom_left[0].second, "4/12");
  EXPECT_TRUE(make_overlay(0, {}).top_right.empty());
}

TEST(Recorder, FrameHasTheRequestedSizeIsNotBlankAndShowsTheOverlay) {
  TempPath dir;
  auto d = raekit::sim::make_data(test_model().get());
  RecorderOptions o = small(dir.path() / "with", "free:overview");
  o.width = 160;
  o.height = 120;
  RecorderOptions plain = o;
  plain.frames_dir = (dir.path() / "without").string();
  plain.overlay = false;
  {
    RunRecorder rec(test_model().get(), o);
    EXPECT_EQ(rec.on_tick(d.get(), 0.0, {.arm1 = "pick", .score = "1/2"}), 1);
    EXPECT_EQ(rec.finish().frames, 1);
    RunRecorder rec2(test_model().get(), plain);
    EXPECT_EQ(rec2.on_tick(d.get(), 0.0), 1);
  }
  const Image img = read_png((dir.path() / "with" / "frame_000000.png").string());
  EXPECT_EQ(img.width, 160);
  EXPECT_EQ(img.height, 120);
  std::set<std::array<uint8_t, 3>> colours;
  for (int y = 0; y < img.height; y += 3)
    for (int x = 0; x < img.width; x += 3) colours.insert(img.pixel(x, y));
  EXPECT_GT(colours.size(), 20u) << "a blank or flat frame";
  const Image bare = read_png((dir.path() / "without" / "frame_000000.png").string());
  ASSERT_EQ(bare.rgb.size(), img.rgb.size());
  EXPECT_NE(bare.rgb, img.rgb) << "the overlay drew nothing";
  // The overlay is text in the corners: the centre is the same picture.
  EXPECT_EQ(bare.pixel(80, 60), img.pixel(80, 60));
}

TEST(Recorder, TwoSecondsAtFiveFpsGiveElevenNumberedFramesWhateverThePeriod) {
  for (double period : {0.01, 0.05, 0.5}) {
    TempPath dir;
    auto d = raekit::sim::make_data(test_model().get());
    RunRecorder rec(test_model().get(), small(dir.path()));
    run(rec, d.get(), 2.0, period);
    EXPECT_NEAR(rec.next_frame_time(), 2.2, 1e-9) << period;
    const RecordingSummary s = rec.finish();
    EXPECT_EQ(s.frames, 11) << period;
    EXPECT_EQ(entries(dir.path()), numbered_frames(11)) << period;
    EXPECT_NE(s.describe().find("11 frames"), std::string::npos) << s.describe();
    if (period == 0.5) {
      EXPECT_EQ(s.renders, 4);  // repeated frames are rendered once per tick
    }
  }
}

TEST(Recorder, TickAtTimeZeroIsFrameZeroAndStaleFramesAreRemoved) {
  TempPath dir;
  fs::create_directories(dir.path());
  for (const char* stale : {"frame_000000.png", "frame_000099.png"})
    write_png((dir.path() / stale).string(), Image{16, 16, std::vector<uint8_t>(16 * 16 * 3)});
  std::FILE* keep = std::fopen((dir.path() / "notes.txt").string().c_str(), "w");
  ASSERT_NE(keep, nullptr);
  std::fclose(keep);
  auto d = raekit::sim::make_data(test_model().get());
  RunRecorder rec(test_model().get(), small(dir.path()));
  run(rec, d.get(), 1.0, 0.01, /*at_start=*/true);
  EXPECT_EQ(rec.finish().frames, 6);
  auto want = numbered_frames(6);
  want.push_back("notes.txt");
  EXPECT_EQ(entries(dir.path()), want);
  EXPECT_EQ(read_png((dir.path() / "frame_000000.png").string()).width, 96);
  EXPECT_THROW((void)rec.on_tick(d.get(), 2.0), std::logic_error);  // after finish()
  EXPECT_EQ(rec.finish().frames, 6);                                // idempotent
}

TEST(Recorder, VideoDecodesWithTheExpectedFrameCountAndDuration) {
  TempPath dir;
  fs::create_directories(dir.path());
  auto d = raekit::sim::make_data(test_model().get());
  RecorderOptions o;
  o.video_path = (dir.path() / "run.mp4").string();
  o.camera = "free:overview";
  o.width = 160;
  o.height = 120;
  o.fps = 5;
  RunRecorder rec(test_model().get(), o);
  run(rec, d.get(), 2.0, 0.01);
  EXPECT_FALSE(fs::exists(dir.path() / "run.mp4")) << "the video appears only on finish()";
  const RecordingSummary s = rec.finish();
  EXPECT_EQ(s.frames, 11);
  ASSERT_EQ(s.videos, std::vector<std::string>{o.video_path});
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"run.mp4"});
  const auto j = ffprobe(dir.path() / "run.mp4");
  ASSERT_EQ(j["streams"].size(), 1u) << j.dump();
  EXPECT_EQ(j["streams"][0]["nb_read_frames"], "11");
  EXPECT_EQ(j["streams"][0]["codec_name"], "h264");
  EXPECT_EQ(j["streams"][0]["pix_fmt"], "yuv420p");
  EXPECT_EQ(j["streams"][0]["width"], 160);
  EXPECT_NEAR(std::stod(j["format"]["duration"].get<std::string>()), 11 / 5.0, 0.05);
}

TEST(Recorder, AbandonedVideoLeavesNothing) {
  TempPath dir;
  fs::create_directories(dir.path());
  auto d = raekit::sim::make_data(test_model().get());
  RecorderOptions o;
  o.video_path = (dir.path() / "run.mp4").string();
  o.camera = "top";
  o.width = 64;
  o.height = 48;
  {
    RunRecorder rec(test_model().get(), o);
    (void)rec.on_tick(d.get(), 0.0);
  }  // no finish(): e.g. the run threw
  EXPECT_TRUE(entries(dir.path()).empty());
}

TEST(Recorder, CameraAllWritesOneSubdirectoryAndVideoPerCamera) {
  TempPath dir;
  auto d = raekit::sim::make_data(test_model().get());
  RecorderOptions o = small(dir.path() / "frames", "all");
  o.width = 64;
  o.height = 48;
  o.video_path = (dir.path() / "frames" / "run.mp4").string();  // inside the new frames dir
  RunRecorder rec(test_model().get(), o);
  run(rec, d.get(), 0.4, 0.01);
  const RecordingSummary s = rec.finish();
  EXPECT_EQ(s.frames, 3);
  const std::vector<std::string> cams = camera_names(test_model().get());
  EXPECT_EQ(s.cameras, cams);
  std::vector<std::string> want;
  for (std::string c : cams) {
    std::replace(c.begin(), c.end(), ':', '_');
    want.push_back(c);
    want.push_back("run_" + c + ".mp4");
    EXPECT_EQ(entries(dir.path() / "frames" / c), numbered_frames(3)) << c;
  }
  std::sort(want.begin(), want.end());
  EXPECT_EQ(entries(dir.path() / "frames"), want);
  EXPECT_EQ(ffprobe(dir.path() / "frames" / "run_top.mp4")["streams"][0]["nb_read_frames"], "3");
  // The cameras differ: "top" and "side" are not the same picture.
  EXPECT_NE(read_png((dir.path() / "frames" / "top" / "frame_000000.png").string()).rgb,
            read_png((dir.path() / "frames" / "side" / "frame_000000.png").string()).rgb);
}

TEST(Recorder, BadCameraIsAnInputErrorListingTheNamesBeforeAnythingIsWritten) {
  TempPath dir;
  try {
    RunRecorder rec(test_model().get(), small(dir.path(), "nosuchcam"));
    FAIL() << "no exception";
  } catch (const raekit::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("nosuchcam"), std::string::npos) << msg;
    EXPECT_NE(msg.find("top, side, free:overview"), std::string::npos) << msg;
    EXPECT_NE(msg.find("all"), std::string::npos) << msg;
  }
  EXPECT_FALSE(fs::exists(dir.path()));
}

TEST(Recorder, TooLargeSizeIsAnInputErrorBeforeAnythingIsWritten) {
  TempPath dir;
  RecorderOptions o = small(dir.path());
  o.width = 1024;  // the test scene's buffer is 800x600
  o.height = 600;
  try {
    RunRecorder rec(test_model().get(), o);
    FAIL() << "no exception";
  } catch (const raekit::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("offwidth"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path()));
  o.width = 800;  // exactly the buffer: fine
  EXPECT_NO_THROW(RunRecorder(test_model().get(), o));
}

TEST(Recorder, MissingFfmpegIsAnErrorNamingThePackageBeforeAnythingIsWritten) {
  TempPath dir;
  RecorderOptions o = small(dir.path() / "frames");
  o.video_path = (dir.path() / "run.mp4").string();
  o.video.ffmpeg = "/nonexistent/ffmpeg";
  fs::create_directories(dir.path());
  try {
    RunRecorder rec(test_model().get(), o);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("apt-get install ffmpeg"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(entries(dir.path()).empty()) << "neither the frames dir nor a video";
  EXPECT_THROW(preflight(o), std::runtime_error);  // the model-free check says the same
  o.video.ffmpeg = "ffmpeg";
  EXPECT_NO_THROW(preflight(o));
  EXPECT_TRUE(entries(dir.path()).empty()) << "preflight writes nothing";
}

TEST(Recorder, UncreatableFramesDirAndMissingVideoDirAreInputErrors) {
  TempPath dir;
  fs::create_directories(dir.path());
  std::FILE* f = std::fopen((dir.path() / "file").string().c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fclose(f);
  EXPECT_THROW(RunRecorder(test_model().get(), small(dir.path() / "file" / "sub")),
               raekit::InputError);
  RecorderOptions o;
  o.video_path = (dir.path() / "no" / "such" / "run.mp4").string();
  EXPECT_THROW(RunRecorder(test_model().get(), o), raekit::InputError);
  EXPECT_THROW(RunRecorder(test_model().get(), RecorderOptions{}), std::invalid_argument);
}

TEST(Recorder, OnTickFromAnotherThreadThrows) {
  TempPath dir;
  auto d = raekit::sim::make_data(test_model().get());
  RunRecorder rec(test_model().get(), small(dir.path()));
  bool threw = false;
  std::thread t([&] {
    try {
      (void)rec.on_tick(d.get(), 0.0);
    } catch (const std::logic_error&) {
      threw = true;
    }
  });
  t.join();
  EXPECT_TRUE(threw);
}

// On the real cell: a World stepped 2 s with a recorder attached ends byte-identical to one
// stepped without.
TEST(RecorderCellSlow, RecordingDoesNotChangeTheSimulation) {
  const auto trial = raekit::orders::load_trial(std::string(RAEKIT_SOURCE_DIR) +
                                                "/orders/default.yaml");
  const raekit::sim::Cell cell = raekit::sim::build_cell(trial, 1);
  auto simulate = [&](RunRecorder* rec) {
    raekit::sim::WorldOptions wo;
    wo.seed = 1;
    raekit::sim::World w(cell.model, cell.parts, trial, wo);
    w.set_suction(0, true);  // something happening besides gravity
    while (w.time() < 2.0 - 1e-9) {
      EXPECT_NE(w.step(), raekit::sim::StepStatus::Unstable);
      if (rec) (void)rec->on_tick(w, {.status = "test"});
    }
    const mjData* d = w.data();
    return std::vector<double>(d->qpos, d->qpos + w.model()->nq);
  };
  TempPath dir;
  RecorderOptions o;
  o.frames_dir = dir.path().string();
  o.width = 320;
  o.height = 240;
  RunRecorder rec(cell.model.get(), o);  // "overview" exists in the cell
  const auto with = simulate(&rec);
  const auto without = simulate(nullptr);
  EXPECT_EQ(rec.finish().frames, 21);  // 2 s at 10 fps
  ASSERT_EQ(with.size(), without.size());
  EXPECT_EQ(std::memcmp(with.data(), without.data(), with.size() * sizeof(double)), 0);
}
