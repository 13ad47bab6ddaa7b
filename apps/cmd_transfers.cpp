// `raekit transfers TRACE.jsonl...`: how long a transfer (a part from where it lies to its slot,
// with its QC check) takes in simulated seconds, per kind (bin, belt, tray, relay) and phase:
// median, p95 and mean over the traces' placed transfers (metrics/transfers.hpp defines them).
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command.hpp"
#include "raekit/common/atomic_file.hpp"
#include "raekit/common/error.hpp"
#include "raekit/metrics/transfers.hpp"

namespace {

struct TransfersArgs {
  std::vector<std::string> traces;
  std::string json_out;
  bool list = false;
};

int run(const TransfersArgs& a) {
  using namespace raekit::metrics;
  try {
    std::vector<Transfer> all;
    for (const auto& path : a.traces) {
      std::ifstream in(path);
      if (!in) throw raekit::InputError(path, 0, "cannot read the trace");
      auto ts = transfers_of_trace(in, path);
      if (a.list)
        for (const auto& t : ts)
          std::cout << fmt::format("{} {:<6} {:>7.2f} {:>6.2f} {} {}\n", path, t.kind, t.start,
                                   t.duration(), t.placed ? "placed" : "not placed", t.task);
      all.insert(all.end(), ts.begin(), ts.end());
    }
    const auto stats = transfer_stats(all);
    int placed = 0;
    for (const auto& t : all) placed += t.placed ? 1 : 0;
    std::cout << fmt::format("{} transfers in {} trace(s), {} placed; simulated seconds\n",
                             all.size(), a.traces.size(), placed);
    for (const auto& [kind, s] : stats) {
      std::cout << fmt::format("\n{}: {} placed, median {:.2f}, p95 {:.2f}, mean {:.2f}\n", kind,
                               s.total.n, s.total.median, s.total.p95, s.total.mean);
      std::cout << fmt::format("  {:<16} {:>7} {:>7} {:>7}\n", "phase", "median", "p95", "mean");
      for (const char* phase : kTransferPhases) {
        const Quantiles& q = s.phases.at(phase);
        std::cout << fmt::format("  {:<16} {:>7.2f} {:>7.2f} {:>7.2f}\n", phase, q.median, q.p95,
                                 q.mean);
      }
    }
    if (!a.json_out.empty())
      raekit::write_file_atomic(a.json_out, to_json(stats).dump(2) + "\n");
    return 0;
  } catch (const raekit::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

}  // namespace

RAEKIT_COMMAND("transfers",
               "Time per transfer (bin, belt, tray, relay) and per phase, from run traces",
               [](CLI::App& sub) -> std::function<int()> {
                 auto a = std::make_shared<TransfersArgs>();
                 sub.add_option("TRACE", a->traces, "Traces written by `raekit run --trace`")
                     ->required();
                 sub.add_option("--json", a->json_out, "Also write the statistics as JSON here");
                 sub.add_flag("--list", a->list, "Print every transfer found (start, duration)");
                 return [a] { return run(*a); };
               });
