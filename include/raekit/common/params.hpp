#pragma once
/// Parameters an algorithm declares for itself, by name, bound to its options' fields (as OMPL's
/// ParamSet): a front end sets them from text ("samples=2") without knowing the algorithm, and
/// lists them (name, current value, what it does). A name the algorithm did not declare, or a
/// value its type cannot take, is refused with a message naming it.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace raekit {

class ParamSet {
 public:
  struct Param {
    std::string name;
    std::string description;
    std::function<std::string()> get;              ///< the current value as text
    std::function<void(const std::string&)> set;   ///< throws std::invalid_argument
  };

  /// Declare `name` bound to `field` (bool, a whole or real number, or a string).
  void declare(std::string name, std::string description, bool& field);
  void declare(std::string name, std::string description, std::size_t& field);
  void declare(std::string name, std::string description, double& field);
  void declare(std::string name, std::string description, std::string& field);
  /// Declare `name` with its own text conversions (e.g. an enum).
  void declare(Param p);

  /// Set `name` from `value`. Throws std::invalid_argument naming the parameter: unknown (with
  /// the declared names) or a value of the wrong kind. The field is unchanged then.
  void set(const std::string& name, const std::string& value) const;
  /// Set from "name=value"; throws std::invalid_argument without '='.
  void set(const std::string& assignment) const;
  [[nodiscard]] bool has(const std::string& name) const;
  [[nodiscard]] const std::vector<Param>& params() const { return params_; }
  /// The declared names, in declaration order, comma-separated ("" when none).
  [[nodiscard]] std::string names() const;

 private:
  std::vector<Param> params_;
};

}  // namespace raekit
