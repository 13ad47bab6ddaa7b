// The picture-making subcommands through the binary: scene export, snapshot, run rendering.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/shell.hpp"
#include "raekit/render/image.hpp"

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
