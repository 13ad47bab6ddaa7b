// The picture-making subcommands through the binary: scene export, snapshot, run rendering.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/shell.hpp"
#include "raekit/render/image.hpp"
#include "render/pixels.hpp"

namespace fs = std::filesystem;

namespace {

/// Run a command with stderr folded into the captured output.
raekit::test::Outcome sh(const std::string& cmd) { return raekit::test::run(cmd + " 2>&1"); }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("raekit_cli_pictures_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

using raekit::test::kBin;
const std::string kOrder = RAEKIT_SOURCE_DIR "/orders/default.yaml";
const std::string kFinal01 = RAEKIT_ARIAC_DIR "/ariac2019_final_01.yaml";

/// Number of distinct colours in an image (a blank frame has one or two).
int colours(const raekit::render::Image& img) {
  std::vector<uint32_t> c;
  for (size_t i = 0; i + 2 < img.rgb.size(); i += 3)
    c.push_back(img.rgb[i] << 16 | img.rgb[i + 1] << 8 | img.rgb[i + 2]);
  std::sort(c.begin(), c.end());
  return static_cast<int>(std::unique(c.begin(), c.end()) - c.begin());
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(CliScene, ExportedCellCompilesWithMujocoTools) {
  const fs::path d = scratch("scene");
  const auto o = sh(kBin + " scene " + kFinal01 + " -o " + (d / "cell.xml").string());
  ASSERT_EQ(o.rc, 0) << o.output;
  EXPECT_NE(o.output.find("24 parts"), std::string::npos) << o.output;
  const auto c = sh("mujoco-compile " + (d / "cell.xml").string() + " " + (d / "cell.mjb").string());
  EXPECT_EQ(c.rc, 0) << c.output;
  EXPECT_GT(fs::file_size(d / "cell.mjb"), 10000u);
}

TEST(CliScene, BadOrderExitsTwoAndWritesNothing) {
  const fs::path d = scratch("scene_bad");
  const auto o = sh(kBin + " scene " + RAEKIT_SOURCE_DIR "/tests/data/orders/bad/unknown_part_type.yaml -o " +
                   (d / "cell.xml").string());
  EXPECT_EQ(o.rc, 2) << o.output;
  EXPECT_NE(o.output.find("unknown_part_type.yaml:"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(d / "cell.xml"));
}

TEST(CliSnapshotSlow, WritesANonBlankPngOfTheRequestedSize) {
  const fs::path d = scratch("snapshot");
  const auto o = sh(kBin + " snapshot " + kOrder + " -o " + (d / "tray.png").string() +
                   " --camera bins_4_6 --size 320x240");
  ASSERT_EQ(o.rc, 0) << o.output;
  const auto img = raekit::render::read_png((d / "tray.png").string());
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 240);
  EXPECT_GT(colours(img), 50);
}

TEST(CliSnapshotSlow, BadCameraOrSizeIsBadInput) {
  const fs::path d = scratch("snapshot_bad");
  auto o = sh(kBin + " snapshot " + kOrder + " -o " + (d / "x.png").string() + " --camera nope");
  EXPECT_EQ(o.rc, 2) << o.output;
  EXPECT_NE(o.output.find("available: overview"), std::string::npos) << o.output;
  o = sh(kBin + " snapshot " + kOrder + " -o " + (d / "x.png").string() + " --size 12xfoo");
  EXPECT_EQ(o.rc, 2) << o.output;
  EXPECT_FALSE(fs::exists(d / "x.png"));
}

// A short run rendered to PNG frames and to a video gives the same metrics as without.
TEST(CliRunRenderSlow, FramesAndVideoDoNotChangeMetrics) {
  const fs::path d = scratch("run_render");
  const std::string common = kBin + " run " + kOrder + " --seed 3 --max-time 4 -q";
  auto o = sh(common + " --out " + (d / "plain.json").string());
  ASSERT_EQ(o.rc, 0) << o.output;
  o = sh(common + " --out " + (d / "framed.json").string() + " --frames " +
         (d / "frames").string() + " --fps 2 --size 160x120 --video " +
         (d / "run.mp4").string());
  ASSERT_EQ(o.rc, 0) << o.output;
  const auto a = read_json(d / "plain.json"), b = read_json(d / "framed.json");
  for (const char* k : {"score", "max_score", "sim_time", "cost", "retries", "failed_commands"})
    EXPECT_EQ(a[k], b[k]) << k;
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(d / "frames")) pngs += e.path().extension() == ".png";
  const double t = a["sim_time"].get<double>();
  EXPECT_EQ(pngs, static_cast<int>(std::floor(t * 2 + 1e-9)) + 1) << "sim_time " << t;
  const auto first = raekit::render::read_png((d / "frames" / "frame_000000.png").string());
  EXPECT_EQ(first.width, 160);
  EXPECT_GT(colours(first), 30);
  o = sh("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
         "stream=nb_read_frames -of csv=p=0 " + (d / "run.mp4").string());
  ASSERT_EQ(o.rc, 0) << o.output;
  EXPECT_EQ(std::stoi(o.output), pngs);
}

TEST(CliRunSlow, MissingFfmpegOrBadCameraFailBeforeTheRun) {
  const fs::path d = scratch("run_bad");
  const auto o = sh(kBin + " run " + kOrder + " --max-time 2 -q --frames " + (d / "f").string() +
                   " --camera nope --out " + (d / "r.json").string());
  EXPECT_EQ(o.rc, 2) << o.output;
  EXPECT_FALSE(fs::exists(d / "r.json"));
}

namespace {

using raekit::render::test::green_pixels;

/// The result without the wall-clock measurements and the files written (not outcomes).
nlohmann::json outcome(nlohmann::json j) {
  for (const char* k : {"wall_time", "planning_time", "peak_rss_mb", "artifacts"}) j.erase(k);
  return j;
}

}  // namespace

// ARIAC final_01 at 0 s: the ghosts of order_0's two shipments (3 products each), one per tray,
// nothing placed yet; --no-ghosts draws none.
TEST(CliSnapshotSlow, Final01AtZeroShowsEveryTargetGhost) {
  const fs::path d = scratch("snapshot_ghosts");
  auto o = sh(kBin + " snapshot " + kFinal01 + " -o " + (d / "trays.png").string() +
              " --camera trays --size 480x360");
  ASSERT_EQ(o.rc, 0) << o.output;
  EXPECT_NE(o.output.find("ghosts on tray 1: order_0 shipment 0 (3 pending)"), std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("ghosts on tray 2: order_0 shipment 1 (3 pending)"), std::string::npos)
      << o.output;
  o = sh(kBin + " snapshot " + kFinal01 + " -o " + (d / "plain.png").string() +
         " --camera trays --size 480x360 --no-ghosts");
  ASSERT_EQ(o.rc, 0) << o.output;
  EXPECT_EQ(o.output.find("ghosts on tray"), std::string::npos) << o.output;
  const auto with = raekit::render::read_png((d / "trays.png").string());
  const auto without = raekit::render::read_png((d / "plain.png").string());
  // Pale blue (pending) ghosts: bluish pixels only in the frame with them, on both halves.
  auto bluish = [](const raekit::render::Image& img, int x0, int x1) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = x0; x < x1; ++x) {
        const auto p = img.pixel(x, y);
        if (p[2] > p[0] + 40 && p[2] > 150) ++n;
      }
    return n;
  };
  EXPECT_GT(bluish(with, 0, 240), 100);
  EXPECT_GT(bluish(with, 240, 480), 100);
  EXPECT_LT(bluish(without, 0, 480), 20);
}

// A run with a video: ghosts or not, the same result; --tray-shots takes a picture of the tray
// at the delivery, where every ghost is green (the default order, fully delivered), and lists it
// in the result's artifacts.
TEST(CliRunRenderSlow, GhostsDoNotChangeTheResultAndTrayShotsAreGreen) {
  const fs::path d = scratch("run_ghosts");
  const std::string common = kBin + " run " + kOrder + " --seed 1 -q --fps 1 --size 160x120";
  auto o = sh(common + " --out " + (d / "ghosts.json").string() + " --video " +
              (d / "ghosts.mp4").string() + " --tray-shots " + (d / "trays").string());
  ASSERT_EQ(o.rc, 0) << o.output;
  o = sh(common + " --out " + (d / "plain.json").string() + " --video " +
         (d / "plain.mp4").string() + " --no-ghosts");
  ASSERT_EQ(o.rc, 0) << o.output;
  const auto g = read_json(d / "ghosts.json"), p = read_json(d / "plain.json");
  EXPECT_EQ(outcome(g), outcome(p));
  EXPECT_EQ(p["artifacts"], nlohmann::json({{"video", (d / "plain.mp4").string()}}));
  ASSERT_TRUE(g["success"].get<bool>()) << g.dump();
  const auto shots = g["artifacts"]["tray_shots"];
  ASSERT_EQ(shots.size(), 1u) << g.dump();
  EXPECT_EQ(shots[0]["order"], "order_0");
  EXPECT_EQ(shots[0]["shipment"], 0);
  EXPECT_DOUBLE_EQ(shots[0]["time"].get<double>(),
                   g["shipments"][0]["delivery_time"].get<double>());
  const int agv = shots[0]["agv"].get<int>();
  EXPECT_EQ(agv, g["shipments"][0]["agv"].get<int>());
  EXPECT_EQ(shots[0]["path"], (d / "trays" / ("default_rae_s1_1_agv" + std::to_string(agv) +
                                              ".png")).string());
  // Every target of the delivered shipment had its part within tolerance: 4 green ghosts.
  EXPECT_EQ(shots[0]["ghosts"], nlohmann::json({{"right", 4}})) << shots.dump();
  const auto img = raekit::render::read_png(shots[0]["path"].get<std::string>());
  EXPECT_EQ(img.width, 240);
  EXPECT_EQ(img.height, 360);
  EXPECT_GT(green_pixels(img), 200u) << "the delivered parts' ghosts are green";
}
