#include <fmt/format.h>

#include <ostream>

#include "raekit/common/error.hpp"
#include "raekit/orders/instances.hpp"
#include "raekit/orders/parse.hpp"

namespace raekit::orders {

namespace {
std::string plural(std::size_t n, const char* word) {
  return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}
}  // namespace

int validate_files(const std::vector<std::string>& paths, std::ostream& out, std::ostream& err,
                   const ValidateOptions& opts) {
  int rc = 0;
  for (const auto& path : paths) {
    try {
      const Trial t = load_trial(path);
      // Seed 0: the counts below do not depend on the run seed except extra faulty parts.
      const auto parts = plan_parts(t, 0);
      std::size_t products = 0, faulty = 0, belt = 0;
      for (const auto& o : t.orders) products += o.products.size() * o.shipment_count;
      for (const auto& p : parts) {
        faulty += p.faulty;
        belt += p.source == PartInstance::Source::Belt;
      }
      if (!opts.quiet) {
        for (const auto& w : t.warnings) err << "warning: " << w << "\n";
        out << fmt::format("{}: ok ({}, {}, {} wanted, {} on the belt, {} faulty, {}, ARIAC {})\n",
                           path, plural(t.orders.size(), "order"), plural(parts.size(), "part"),
                           plural(products, "product"), belt, faulty,
                           plural(t.warnings.size(), "warning"), t.year);
      }
    } catch (const InputError& e) {
      err << e.what() << "\n";
      rc = kExitBadInput;
    }
  }
  out.flush();
  err.flush();
  return rc;
}

}  // namespace raekit::orders
