// libFuzzer target: everything `raekit validate` runs on an order file (parse_trial with its
// checks, plan_parts for two seeds, the achievable score), on arbitrary bytes. A malformed file
// must end in raekit::InputError naming a line inside the text (or 0: the whole file); any other
// exception, a crash or a sanitizer report is a finding. scripts/fuzz orders SECONDS runs it.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>

#include "raekit/common/error.hpp"
#include "raekit/metrics/achievable.hpp"
#include "raekit/orders/instances.hpp"
#include "raekit/orders/parse.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const raekit::orders::Trial t = raekit::orders::parse_trial(text, "fuzz.yaml");
    // Seed 0 as validate_files, seed 1 as validate's achievable line (faulty draws, jitter).
    (void)raekit::orders::plan_parts(t, 0);
    (void)raekit::metrics::achievable_score(t, raekit::orders::plan_parts(t, 1));
  } catch (const raekit::InputError& e) {
    // The line must be one of the text's (yaml-cpp may point one past the last newline).
    const long lines = 1 + std::count(text.begin(), text.end(), '\n');
    if (e.file() != "fuzz.yaml" || e.line() < 0 || e.line() > lines + 1) {
      std::fprintf(stderr, "bad location: %s (text has %ld lines)\n", e.what(), lines);
      std::abort();
    }
  }
  return 0;
}
