#pragma once
// The t-bots agent: Measures in, Actions out. Per cycle: hear the team, estimate the pose (EKF), map the
// IR readings, note beacon sightings (delay-corrected) and the ground, update the shared team knowledge,
// run the mode machine, drive (Tangent Bug or point tracking), choose the sensor requests, and Say the
// team message.
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tbots/agent/brain.hpp"
#include "tbots/agent/point_tracker.hpp"
#include "tbots/behaviour/arena_frame.hpp"
#include "tbots/behaviour/behaviour_config.hpp"
#include "tbots/behaviour/mode_machine.hpp"
#include "tbots/navigation/obstacle_memory.hpp"
#include "tbots/navigation/pose_filter.hpp"
#include "tbots/navigation/sensor_scheduler.hpp"
#include "tbots/navigation/tangent_bug.hpp"
#include "tbots/team/team_knowledge.hpp"

namespace tbots::agent {

struct AgentConfig {
  int own_slot = 1;      ///< grid slot 1..9 (the From of our messages)
  int team_size = 5;
  behaviour::BehaviourConfig behaviour;
  navigation::PoseFilterConfig pose;
  navigation::ObstacleMemoryConfig memory;
  navigation::TangentBugConfig bug;
  PointTrackerConfig tracker;
  /// Ranges of every part.
  [[nodiscard]] Status validate() const;
};

/// One line per notable event (mode transitions), for the agent's log.
struct BrainNote {
  Tick time = 0;
  std::string text;
};

class TeamBrain final : public Brain {
 public:
  /// Precondition: config.validate() is ok.
  explicit TeamBrain(AgentConfig config);

  void start(const SimParameters& parameters) override;
  protocol::Actions step(const protocol::Measures& measures) override;

  [[nodiscard]] behaviour::Mode mode() const { return machine_.mode(); }
  [[nodiscard]] const navigation::PoseFilter& pose_filter() const { return filter_; }
  [[nodiscard]] const team::TeamKnowledge& team() const { return team_; }
  [[nodiscard]] const behaviour::ModeMachine& machine() const { return machine_; }
  /// The last decision of the mode machine and the last Tangent Bug output (logs, debugging).
  [[nodiscard]] const behaviour::Decision& last_decision() const { return last_decision_; }
  [[nodiscard]] const navigation::BugOutput& last_bug() const { return last_bug_; }
  /// Notes produced since the last call (mode transitions with reasons).
  std::vector<BrainNote> take_notes();

 private:
  struct PastPose {
    Tick cycle = 0;  // own cycle count (Measures seen)
    navigation::Pose2 pose;
    bool heading_known = false;
  };

  [[nodiscard]] std::optional<team::Bearing> sighting(const protocol::Measures& m) const;
  [[nodiscard]] std::vector<std::string> requests(const behaviour::Decision& d);
  void observe_extent(const navigation::Pose2& pose, const navigation::IrReadings& ir);

  AgentConfig config_;
  SimParameters parameters_;
  navigation::PoseFilter filter_;
  navigation::ObstacleMemory memory_;
  navigation::TangentBug bug_;
  navigation::SensorScheduler scheduler_;
  team::TeamKnowledge team_;
  behaviour::ArenaFrame arena_;
  behaviour::ModeMachine machine_;
  std::deque<PastPose> history_;  // the last poses, for sensors that report old values
  navigation::MotorCommand last_command_;
  navigation::NavStatus nav_status_ = navigation::NavStatus::Running;
  std::string nav_reason_;
  int ground_streak_ = 0;
  std::optional<int> last_ground_;
  std::optional<Tick> last_time_;
  Tick cycle_ = 0;
  std::size_t transitions_reported_ = 0;
  std::vector<BrainNote> notes_;
  behaviour::Decision last_decision_;
  navigation::BugOutput last_bug_;
};

/// A TeamBrain behind the Brain interface.
std::unique_ptr<Brain> make_team_brain(const AgentConfig& config);

}  // namespace tbots::agent
