// `raekit validate ORDER...`: parse and check order files (exit 0 all valid, 2 otherwise).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "raekit/orders/parse.hpp"

namespace {

struct ValidateArgs {
  std::vector<std::string> files;
  bool quiet = false;
};

}  // namespace

RAEKIT_COMMAND("validate", "Check ARIAC order files: exit 0 when all are valid, 2 otherwise",
               [](CLI::App& sub) -> std::function<int()> {
                 auto args = std::make_shared<ValidateArgs>();
                 sub.add_option("ORDER", args->files, "Order files (ARIAC trial YAML)")
                     ->required();
                 sub.add_flag("-q,--quiet", args->quiet, "Print errors only");
                 return [args] {
                   raekit::orders::ValidateOptions opts;
                   opts.quiet = args->quiet;
                   return raekit::orders::validate_files(args->files, std::cout, std::cerr, opts);
                 };
               });
