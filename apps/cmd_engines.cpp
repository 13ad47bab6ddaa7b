// `raekit engines`: the registered engines, what each does, and the parameters each declares
// (name, default, meaning), which `raekit run --engine E --param NAME=VALUE` sets.
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "command.hpp"
#include "raekit/common/params.hpp"
#include "raekit/domain/engines.hpp"
#include "raekit/domain/run.hpp"

RAEKIT_COMMAND("engines", "List the engines and the parameters each declares (run --param)",
               ([](CLI::App&) -> std::function<int()> {
                 return []() -> int {
                   for (const auto& name : raekit::domain::engine_names()) {
                     raekit::domain::RunOptions defaults;  // the run's defaults, as bound
                     defaults.engine = name;
                     const raekit::ParamSet ps = defaults.engine_params();
                     std::cout << name << ": " << raekit::domain::engine_info(name).description
                               << "\n";
                     for (const auto& p : ps.params())
                       std::cout << fmt::format("  {:<14} {:<24} {}\n", p.name, p.get(),
                                                p.description);
                     if (ps.params().empty()) std::cout << "  (no parameters)\n";
                   }
                   return 0;
                 };
               }));
