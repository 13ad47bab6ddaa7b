// `raekit report DIR -o report.html` through the binary, on a small sweep made by the fake runner
// (RAEKIT_FAKE_RUNNER=1: no simulation) whose runs.jsonl is then given lost lines, causes, a tray
// shot, a trace and a video as real runs have them: what the page shows, that it needs no
// network, bad input (exit 2, `file:line`, nothing written), and the page in headless Chromium
// (ReportBrowserSlow: skipped when chromium is not installed).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/shell.hpp"
#include "raekit/render/image.hpp"

namespace fs = std::filesystem;

namespace {

using raekit::test::kBin;
using raekit::test::Outcome;
using raekit::test::q;
using raekit::test::run;

using raekit::test::slurp;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

/// A fake sweep (orders a, b; rae and rae-plan; seeds 1-3) in a temp directory, with run
/// (a.yaml, rae, seed 1) given what a real run writes: lost lines, lost_by_cause, a tray shot
/// (a 24x36 PNG, green), a trace and a video.
struct SweepBox {
  fs::path dir;
  std::string shot_png;  ///< the tray shot's bytes
  SweepBox() {
    std::random_device rd;
    dir = fs::temp_directory_path() / ("raekit-report-cli-" + std::to_string(rd()));
    fs::create_directories(dir / "art");
    std::ofstream(dir / "a.yaml") << "# stand-in\n";
    std::ofstream(dir / "b.yaml") << "# stand-in\n";
    const Outcome s = sh("RAEKIT_FAKE_RUNNER=1 " + q(kBin) +
                         " sweep --orders a.yaml b.yaml --seeds 1-3 --jobs 2 --out out -q");
    EXPECT_EQ(s.rc, 0) << s.output;
    raekit::render::Image img;
    img.width = 24;
    img.height = 36;
    img.rgb.assign(24 * 36 * 3, 0);
    for (std::size_t i = 1; i < img.rgb.size(); i += 3) img.rgb[i] = 200;
    raekit::render::write_png((dir / "art" / "a_rae_s1_1_agv2.png").string(), img);
    shot_png = slurp(dir / "art" / "a_rae_s1_1_agv2.png");
    std::ofstream(dir / "art" / "a_rae_s1.jsonl") << "{\"t\":0}\n";
    std::ofstream(dir / "art" / "a_rae_s1.mp4") << "not really a video\n";

    std::vector<nlohmann::json> runs;
    std::istringstream in(slurp(dir / "out" / "runs.jsonl"));
    for (std::string line; std::getline(in, line);) runs.push_back(nlohmann::json::parse(line));
    for (auto& r : runs) {
      if (r["order"] != "a.yaml" || r["engine"] != "rae" || r["seed"] != 1) continue;
      r["success"] = false;
      r["score"] = r["max_score"].get<int>() - 2;
      r["lost"] = {"order_0 shipment 0 part_1 (pulley_part): flipping not supported",
                   "order_0 shipment 0: 1 part(s) missing (pulley_part x1)"};
      r["lost_by_cause"] = {{"flipping", 2}};
      r["artifacts"] = {{"trace", "art/a_rae_s1.jsonl"},
                        {"video", "art/a_rae_s1.mp4"},
                        {"tray_shots",
                         {{{"agv", 2}, {"order", "order_0"}, {"shipment", 0}, {"time", 107.8},
                           {"path", "art/a_rae_s1_1_agv2.png"}}}}};
    }
    std::ofstream out(dir / "out" / "runs.jsonl", std::ios::trunc);
    for (const auto& r : runs) out << r.dump() << "\n";
  }
  ~SweepBox() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  /// `cd DIR && CMDLINE 2>&1`
  [[nodiscard]] Outcome sh(const std::string& cmdline) const {
    return run("cd " + q(dir.string()) + " && " + cmdline + " 2>&1");
  }
  [[nodiscard]] Outcome report(const std::string& args) const {
    return sh(q(kBin) + " report " + args);
  }
};

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 |
                       (unsigned char)bytes[i + 2];
    for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

}  // namespace

TEST(CliReport, ShowsTheTablesPlotsAndEveryRunWithItsFiles) {
  SweepBox sb;
  const Outcome o = sb.report("out -o out/report.html");
  ASSERT_EQ(o.rc, 0) << o.output;
  EXPECT_NE(o.output.find("out/report.html: 12 runs, 1 tray shots"), std::string::npos) << o.output;
  const std::string page = slurp(sb.dir / "out" / "report.html");
  // Self-contained: no script, stylesheet, image or font from anywhere else.
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(page.find("url(http"), std::string::npos);
  EXPECT_EQ(page.find("href=\"http"), std::string::npos);
  EXPECT_EQ(page.find("@import"), std::string::npos);
  // Summary: one row per (order, engine); plots inline (score / achievable, success, losses).
  EXPECT_NE(page.find("<th>success [95% CI]</th>"), std::string::npos);
  for (const char* row : {"<tr><td>a</td><td>rae</td><td class=\"n\">3</td>",
                          "<tr><td>a</td><td>rae-plan</td><td class=\"n\">3</td>",
                          "<tr><td>b</td><td>rae</td><td class=\"n\">3</td>",
                          "<tr><td>b</td><td>rae-plan</td><td class=\"n\">3</td>"})
    EXPECT_NE(page.find(row), std::string::npos) << row;
  EXPECT_EQ(count(page, "<svg"), 3u);
  EXPECT_NE(page.find("Score / achievable per order"), std::string::npos);
  // Lost by cause: the 2 flipping points of run (a, rae, 1).
  EXPECT_NE(page.find("<tr><td>flipping</td><td class=\"n\">2</td><td class=\"n\">0</td></tr>"),
            std::string::npos);
  // Paired: its header and one row per order, as scripts/sweep_stats.py computes it.
  EXPECT_EQ(count(page, "→"), 1u + 2u);
  EXPECT_NE(page.find("<th>success rae → rae-plan</th>"), std::string::npos);
  // Per run: 12 rows; the edited one with its lost lines, tray shot (inline) and links.
  EXPECT_EQ(count(page, "<tr class=\"pass\">") + count(page, "<tr class=\"fail\">"), 12u);
  EXPECT_NE(page.find("<li>order_0 shipment 0 part_1 (pulley_part): flipping not supported</li>"),
            std::string::npos);
  EXPECT_NE(page.find("src=\"data:image/png;base64," + base64(sb.shot_png) + "\""),
            std::string::npos);
  EXPECT_NE(page.find("title=\"tray 2: order_0 shipment 0 at 107.8 s\""), std::string::npos);
  // Links relative to the page (out/), to files that exist.
  EXPECT_NE(page.find("<a href=\"../art/a_rae_s1.jsonl\">trace</a>"), std::string::npos);
  EXPECT_NE(page.find("<a href=\"../art/a_rae_s1.mp4\">video</a>"), std::string::npos);
  // No scratch file left beside it.
  for (const auto& e : fs::directory_iterator(sb.dir / "out"))
    EXPECT_EQ(e.path().filename().string().rfind(".report", 0), std::string::npos) << e.path();
}

TEST(CliReport, BadInputIsFileLineAndExit2AndWritesNothing) {
  SweepBox sb;
  // Not a sweep directory.
  Outcome o = sb.report("nope -o r.html");
  EXPECT_EQ(o.rc, 2) << o.output;
  EXPECT_NE(o.output.find("nope: not a directory"), std::string::npos) << o.output;
  o = sb.report("art -o r.html");
  EXPECT_EQ(o.rc, 2) << o.output;
  EXPECT_NE(o.output.find("art/runs.jsonl: no runs.jsonl here"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(sb.dir / "r.html"));
  // The output's directory must exist.
  o = sb.report("out -o missing/r.html");
  EXPECT_EQ(o.rc, 2) << o.output;
  EXPECT_NE(o.output.find("missing/r.html: the directory"), std::string::npos) << o.output;

  // A broken line (not the last): its line number; an earlier report stays as it was.
  ASSERT_EQ(sb.report("out -o out/report.html").rc, 0);
  const std::string before = slurp(sb.dir / "out" / "report.html");
  std::string lines = slurp(sb.dir / "out" / "runs.jsonl");
  const auto second = lines.find('\n') + 1;
  lines.insert(second, "{\"order\": \"a.yaml\", \"broken\n");
  std::ofstream(sb.dir / "out" / "runs.jsonl", std::ios::trunc) << lines;
  o = sb.report("out -o out/report.html");
  EXPECT_EQ(o.rc, 2) << o.output;
  EXPECT_TRUE(std::regex_search(o.output, std::regex("out/runs\\.jsonl:2: "))) << o.output;
  EXPECT_EQ(slurp(sb.dir / "out" / "report.html"), before);

  // The script itself, on a line that is JSON but not a result.
  const std::string first_line = lines.substr(0, second);
  std::ofstream(sb.dir / "out" / "runs.jsonl", std::ios::trunc)
      << first_line << "{\"order\": \"a.yaml\"}\n" << "{\"x\": 1}\n";
  o = sb.sh(q(std::string(RAEKIT_SOURCE_DIR) + "/scripts/report_sweep") + " out -o out/direct.html");
  EXPECT_EQ(o.rc, 2) << o.output;
  EXPECT_NE(o.output.find("out/runs.jsonl:2: not a run result: no 'engine'"), std::string::npos)
      << o.output;
  EXPECT_FALSE(fs::exists(sb.dir / "out" / "direct.html"));
}

TEST(CliReportBrowserSlow, TheReportLoadsInHeadlessChromiumAndShowsTheTable) {
  if (run("command -v chromium >/dev/null 2>&1").rc != 0)
    GTEST_SKIP() << "chromium is not installed (Debian: apt-get install chromium; "
                    "scripts/setup --test installs it)";
  SweepBox sb;
  ASSERT_EQ(sb.report("out -o out/report.html").rc, 0);
  const std::string url = "file://" + (sb.dir / "out" / "report.html").string();
  const std::string chrome =
      "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
      "--user-data-dir=" + q((sb.dir / "chrome").string()) + " --enable-logging=stderr --v=0 ";
  // The DOM as the browser built it: the tables are there, parsed.
  const Outcome dom = sb.sh(chrome + "--dump-dom " + q(url) + " 2>" + q((sb.dir / "dom.err").string()));
  ASSERT_EQ(dom.rc, 0) << dom.output << slurp(sb.dir / "dom.err");
  EXPECT_NE(dom.output.find("<th>success [95% CI]</th>"), std::string::npos);
  EXPECT_EQ(count(dom.output, "<tr class=\"pass\">") + count(dom.output, "<tr class=\"fail\">"),
            12u);
  EXPECT_EQ(count(dom.output, "<svg"), 3u);
  // No console error, no resource that failed to load.
  const std::string err = slurp(sb.dir / "dom.err");
  EXPECT_EQ(err.find("CONSOLE"), std::string::npos) << err;
  EXPECT_EQ(err.find("net::ERR"), std::string::npos) << err;
  // And a screenshot that is not blank: the page rendered.
  const Outcome shot = sb.sh(chrome + "--window-size=1200,900 --screenshot=" +
                             q((sb.dir / "shot.png").string()) + " " + q(url));
  ASSERT_EQ(shot.rc, 0) << shot.output;
  const raekit::render::Image img = raekit::render::read_png((sb.dir / "shot.png").string());
  ASSERT_EQ(img.width, 1200);
  ASSERT_EQ(img.height, 900);
  std::size_t dark = 0, light = 0;
  for (int y = 0; y < img.height; y += 3)
    for (int x = 0; x < img.width; x += 3) {
      const auto p = img.pixel(x, y);
      const int v = p[0] + p[1] + p[2];
      if (v < 200) ++dark;
      if (v > 700) ++light;
    }
  EXPECT_GT(light, 1000u);  // the page's white background
  EXPECT_GT(dark, 500u);    // text, table borders, plots
}
