#include "raekit/domain/engines.hpp"

#include <map>
#include <mutex>

#include <fmt/format.h>

#include "raekit/common/error.hpp"
#include "raekit/planning/selector.hpp"

namespace raekit::domain {

namespace {

std::map<std::string, SelectorFactory>& registry() {
  static std::map<std::string, SelectorFactory> r = {
      {"rae", [](const SelectorContext& c) {
         EngineSelector e;
         e.selector = std::make_unique<planning::ArbitrarySelector>(c.seed);
         return e;
       }}};
  return r;
}
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

void register_engine(const std::string& name, SelectorFactory factory) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry()[name] = std::move(factory);
}

bool engine_known(const std::string& name) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  return registry().count(name) > 0;
}

std::vector<std::string> engine_names() {
  std::lock_guard<std::mutex> lock(registry_mutex());
  std::vector<std::string> out;
  for (const auto& [n, f] : registry()) out.push_back(n);
  return out;
}

EngineSelector make_selector(const std::string& name, const SelectorContext& ctx) {
  SelectorFactory f;
  {
    std::lock_guard<std::mutex> lock(registry_mutex());
    auto it = registry().find(name);
    if (it == registry().end()) {
      std::string known;
      for (const auto& [n, g] : registry()) known += (known.empty() ? "" : ", ") + n;
      throw InputError("engine", 0, fmt::format("unknown engine '{}' (known: {})", name, known));
    }
    f = it->second;
  }
  return f(ctx);
}

}  // namespace raekit::domain
