#include "controller_factory.h"

#include "core/error.h"
#include "learned_controllers.h"
#include "rule_based_controller.h"

namespace xpmarl {

const std::vector<std::string>& knownControllers() {
  static const std::vector<std::string> names{"rule", "m1", "m2", "m3", "m4", "m5"};
  return names;
}

std::string controllerNameProblem(const std::string& name) {
  std::string known;
  for (const auto& k : knownControllers()) {
    if (k == name) return "";
    known += (known.empty() ? "" : ", ") + k;
  }
  return "unknown controller '" + name + "' (known: " + known + ")";
}

bool controllerHasActionSlots(const std::string& name) {
  return name != "rule" && usesActionSlots(parseModelVariant(name));
}

std::unique_ptr<Controller> makeController(const ControllerSpec& spec, std::shared_ptr<PolicySet> weights) {
  if (const std::string problem = controllerNameProblem(spec.name); !problem.empty()) throw Error(problem);
  if (spec.name == "rule") {
    RuleBasedControllerDef rule;
    if (spec.rule_lookahead > 0) rule.lookahead = spec.rule_lookahead;
    return std::make_unique<RuleBasedController>(rule);
  }
  LearnedControllerDef def;
  def.variant = parseModelVariant(spec.name);
  def.policy = spec.policy;
  def.seed = spec.seed;
  def.level_batched = spec.level_batched;
  def.sample_actions = spec.sample_actions;
  def.noise_reference_layout = spec.noise_reference_layout;
  def.zero_slots = spec.zero_slots;
  if (weights) return std::make_unique<LearnedController>(def, std::move(weights));
  return std::make_unique<LearnedController>(def);
}

}  // namespace xpmarl
