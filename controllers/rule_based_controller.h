#pragma once
// The rule-based baseline (not a learned policy): pure-pursuit path following on each agent's reference
// path plus gap keeping to whatever is in a box ahead of it (agents and SUMO-driven vehicles alike).
// When two agents block each other, the lower agent index goes first, so the rules cannot deadlock a pair.
#include <string>

#include "controller.h"

namespace xpmarl {

struct RuleBasedControllerDef {
  double lookahead = 0.25;     // m, pure-pursuit look-ahead along the path
  double cruise_speed = 1.0;   // m/s command (0.8 m/s actual under the VMAS drag filter)
  double watch_length = 0.6;   // m ahead of the front bumper that is watched for obstacles
  double watch_half_width = 0.11;  // m either side of the centre line of the vehicle
  double standstill_gap = 0.06;    // m kept to the obstacle ahead
  double gap_gain = 2.0;           // 1/s: commanded speed per metre of free gap
};

// "" if every field is finite and in range (lookahead, cruise_speed, watch_length, watch_half_width and gap_gain
// > 0, standstill_gap >= 0), else the first problem as "lookahead must be a number > 0".
std::string ruleDefProblem(const RuleBasedControllerDef& def);
// True if def's look-ahead is the baseline's (the one field that configs and command lines change).
bool hasBaselineLookahead(const RuleBasedControllerDef& def);

class RuleBasedController final : public Controller {
 public:
  // Throws Error (ruleDefProblem) for a definition out of range.
  explicit RuleBasedController(RuleBasedControllerDef def = {});
  // Names a look-ahead other than the default, so that reports say which rule drove.
  std::string name() const override;
  bool isLearned() const override { return false; }
  std::vector<CavCommand> act(const XpEnv& env) override;
  std::vector<CavCommand> act(const CoSimulation& world);
  const ObservationMatrix& lastDecisionObservations() const override { return last_observations_; }
  const std::vector<int>& lastRank() const override { return no_rank_; }

 private:
  RuleBasedControllerDef def_;
  ObservationMatrix last_observations_;
  std::vector<int> no_rank_;
};

}  // namespace xpmarl
