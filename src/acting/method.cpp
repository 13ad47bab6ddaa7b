#include "raekit/acting/method.hpp"

#include <stdexcept>

namespace raekit::acting {

std::string MethodInstance::to_string() const { return method + "(" + join(params) + ")"; }

void MethodTemplate::validate() const {
  if (name.empty()) throw std::invalid_argument("method with an empty name (task '" + task + "')");
  if (task.empty()) throw std::invalid_argument("method " + name + ": empty task name");
  if (!body) throw std::invalid_argument("method " + name + " for task " + task + ": no body");
}

void MethodLibrary::add(MethodTemplate method) {
  method.validate();
  auto& list = methods_[method.task];
  for (const MethodTemplate& m : list)
    if (m.name == method.name)
      throw std::invalid_argument("task " + method.task + " already has a method " + method.name);
  list.push_back(std::move(method));
}

const std::vector<MethodTemplate>& MethodLibrary::methods(const std::string& task) const {
  static const std::vector<MethodTemplate> kNone;
  auto it = methods_.find(task);
  return it == methods_.end() ? kNone : it->second;
}

std::vector<MethodInstance> MethodLibrary::instances(const Task& task, const State& state) const {
  std::vector<MethodInstance> out;
  for (const MethodTemplate& m : methods(task.name)) {
    const std::vector<Values> bindings =
        m.params ? m.params(task, state) : std::vector<Values>{Values{}};
    for (const Values& params : bindings) {
      if (m.applicable && !m.applicable(task, params, state)) continue;
      out.push_back(MethodInstance{m.name, task, params, m.body, m.finally});
    }
  }
  return out;
}

}  // namespace raekit::acting
