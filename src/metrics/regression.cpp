#include "raekit/metrics/regression.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>
#include <utility>

#include "raekit/common/error.hpp"
#include "raekit/metrics/sweep_runner.hpp"

namespace raekit::metrics {

namespace {

std::string fmt_mean(const Summary& s) {
  if (s.n == 0) return "-";
  return fmt::format("{:.3f} ± {:.3f} (n {})", s.mean, s.stderr_, s.n);
}

std::string fmt_rate(const GroupStats& g) {
  return fmt::format("{:.3f} [{:.3f}, {:.3f}] ({}/{})", g.success_rate(), g.success_ci.lo,
                     g.success_ci.hi, g.successes, g.runs);
}

/// `worse_if_higher`: a rise is bad (cost, time); otherwise a fall is (score).
void check_mean(const GroupStats& b, const GroupStats& c, const char* metric, const Summary& sb,
                const Summary& sc, double tol, double sigmas, bool worse_if_higher,
                std::vector<Finding>& out) {
  if (sb.n == 0 || sc.n == 0) return;
  const double diff = worse_if_higher ? sc.mean - sb.mean : sb.mean - sc.mean;
  const double se = std::hypot(sb.stderr_, sc.stderr_);
  const double margin = tol * std::abs(sb.mean);
  if (diff > margin && diff > sigmas * se) {
    out.push_back({true, b.order, b.engine, metric, fmt_mean(sb), fmt_mean(sc),
                   fmt::format("{} by {:.3f} ({:+.1f}%): beyond {:.0f}% and {:g} SE ({:.3f})",
                               worse_if_higher ? "up" : "down", diff,
                               sb.mean != 0.0 ? 100.0 * diff / std::abs(sb.mean) : 0.0,
                               100.0 * tol, sigmas, sigmas * se)});
  }
}

}  // namespace

void CheckOptions::validate() const {
  const auto ok = [](double x) { return std::isfinite(x) && x >= 0.0; };
  if (!ok(cost_tol)) throw InputError("--cost-tol", 0, "must be a number >= 0");
  if (!ok(sim_time_tol)) throw InputError("--time-tol", 0, "must be a number >= 0");
  if (!ok(score_tol)) throw InputError("--score-tol", 0, "must be a number >= 0");
  if (!ok(sigmas)) throw InputError("--sigmas", 0, "must be a number >= 0");
}

int CheckReport::regressions() const {
  return int(std::count_if(findings.begin(), findings.end(),
                           [](const Finding& f) { return f.regression; }));
}

CheckReport check_regressions(const std::vector<GroupStats>& baseline,
                              const std::vector<GroupStats>& current, const CheckOptions& opts) {
  opts.validate();
  using Key = std::pair<std::string, std::string>;
  std::map<Key, const GroupStats*> base, cur;
  for (const auto& g : baseline) base[{g.order, g.engine}] = &g;
  for (const auto& g : current) cur[{g.order, g.engine}] = &g;
  CheckReport rep;
  for (const auto& [key, b] : base) {
    const auto it = cur.find(key);
    if (it == cur.end()) {
      rep.findings.push_back({true, key.first, key.second, "group", fmt::format("{} runs", b->runs),
                              "missing", "no runs of this order and engine in NEW"});
      continue;
    }
    const GroupStats& c = *it->second;
    ++rep.compared;
    if (c.success_rate() < b->success_ci.lo)
      rep.findings.push_back({true, b->order, b->engine, "success rate", fmt_rate(*b),
                              fmt_rate(c),
                              fmt::format("below the baseline's 95% interval (lo {:.3f})",
                                          b->success_ci.lo)});
    check_mean(*b, c, "mean score", b->score, c.score, opts.score_tol, opts.sigmas, false,
               rep.findings);
    check_mean(*b, c, "mean cost", b->cost, c.cost, opts.cost_tol, opts.sigmas, true,
               rep.findings);
    check_mean(*b, c, "mean sim time", b->sim_time, c.sim_time, opts.sim_time_tol, opts.sigmas,
               true, rep.findings);
  }
  for (const auto& [key, c] : cur)
    if (!base.count(key))
      rep.findings.push_back({false, key.first, key.second, "group", "missing",
                              fmt::format("{} runs", c->runs), "new group (not in the baseline)"});
  return rep;
}

std::string format_check_report(const CheckReport& report) {
  std::string out;
  const int bad = report.regressions();
  if (bad == 0)
    out = fmt::format("check: ok: {} group(s) compared, nothing got worse\n", report.compared);
  else
    out = fmt::format("check: FAILED: {} regression(s) ({} group(s) compared)\n", bad,
                      report.compared);
  if (report.findings.empty()) return out;
  const std::vector<std::string> head = {"", "order", "engine", "metric", "baseline", "new", "why"};
  std::vector<std::vector<std::string>> rows;
  for (const auto& f : report.findings)
    rows.push_back({f.regression ? "WORSE" : "info", f.order, f.engine, f.metric, f.baseline,
                    f.current, f.why});
  std::vector<std::size_t> w(head.size());
  // Display width: count UTF-8 code points (the ± sign is two bytes).
  const auto width = [](const std::string& s) {
    return std::size_t(std::count_if(s.begin(), s.end(), [](char ch) {
      return (static_cast<unsigned char>(ch) & 0xC0) != 0x80;
    }));
  };
  for (std::size_t i = 0; i < head.size(); ++i) {
    w[i] = width(head[i]);
    for (const auto& r : rows) w[i] = std::max(w[i], width(r[i]));
  }
  const auto line = [&](const std::vector<std::string>& cells) {
    std::string s;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      s += cells[i];
      if (i + 1 < cells.size()) s += std::string(w[i] - width(cells[i]) + 2, ' ');
    }
    return s + "\n";
  };
  out += line(head);
  for (const auto& r : rows) out += line(r);
  return out;
}

int run_check(const std::filesystem::path& baseline, const std::filesystem::path& current,
              const CheckOptions& opts, std::ostream& out) {
  opts.validate();
  const auto b = read_summary(baseline);
  const auto c = read_summary(current);
  const CheckReport rep = check_regressions(b, c, opts);
  out << format_check_report(rep);
  out.flush();
  return rep.ok() ? 0 : 1;
}

}  // namespace raekit::metrics
