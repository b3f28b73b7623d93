#pragma once
// The paper's behaviour layers (agent/behaviour/) behind the firmware's Behaviour seam: each
// adapter picks this frame's sighting of the other robot out of the sighting history, passes the
// belief map, the stuck flag and the planner's arrival/reachability, and turns the layer's output
// into a BehaviourDecision (mode name, goal, flee, random walk, prediction for telemetry and the
// summary).

#include <optional>

#include "agent/behaviour.hpp"
#include "agent/behaviour/direct_evader.hpp"
#include "agent/behaviour/evader.hpp"
#include "agent/behaviour/naive_pursuer.hpp"
#include "agent/behaviour/pursuer.hpp"
#include "agent/config.hpp"

namespace pe::agent {

// Settings of the behaviour layers from the agent configuration (behaviour and control blocks).
behaviour::PursuerSettings PursuerSettingsFor(const AgentConfig& config);
behaviour::EvaderSettings EvaderSettingsFor(const AgentConfig& config);
behaviour::NaivePursuerSettings NaivePursuerSettingsFor(const AgentConfig& config);
behaviour::DirectEvaderSettings DirectEvaderSettingsFor(const AgentConfig& config);

// The other robot's position in this frame (the newest sighting stamped now_s of a robot of class
// `wanted`; robots of unknown class count too), if any.
std::optional<Vec2> SightingNow(const BehaviourInput& in, RobotClass wanted);

class PursuerAdapter : public Behaviour {
 public:
  explicit PursuerAdapter(const AgentConfig& config);
  std::vector<std::string> ModeNames() const override;
  BehaviourDecision Decide(const BehaviourInput& in) override;
  const behaviour::PursuerBehaviour& layer() const { return layer_; }

 private:
  behaviour::PursuerBehaviour layer_;
  double approach_m_;  // closer than this to the evader in sight: no Algorithm 2
};

// The naive baseline pursuer (behaviour.pursuer_kind: naive), with the same final approach as
// PursuerAdapter's (no Algorithm 2 next to the evader in sight).
class NaivePursuerAdapter : public Behaviour {
 public:
  explicit NaivePursuerAdapter(const AgentConfig& config);
  std::vector<std::string> ModeNames() const override;
  BehaviourDecision Decide(const BehaviourInput& in) override;

 private:
  behaviour::NaivePursuerBehaviour layer_;
  double approach_m_;
};

class EvaderAdapter : public Behaviour {
 public:
  // Throws InputError when the configuration has no goal.
  explicit EvaderAdapter(const AgentConfig& config);
  std::vector<std::string> ModeNames() const override;
  BehaviourDecision Decide(const BehaviourInput& in) override;
  const behaviour::EvaderBehaviour& layer() const { return layer_; }

 private:
  behaviour::EvaderBehaviour layer_;
};

// The direct baseline evader (behaviour.evader_kind: direct); under evader_intent survive it
// holds instead of heading for its goal.
class DirectEvaderAdapter : public Behaviour {
 public:
  // Throws InputError when the configuration has no goal.
  explicit DirectEvaderAdapter(const AgentConfig& config);
  std::vector<std::string> ModeNames() const override;
  BehaviourDecision Decide(const BehaviourInput& in) override;

 private:
  behaviour::DirectEvaderBehaviour layer_;
};

}  // namespace pe::agent
