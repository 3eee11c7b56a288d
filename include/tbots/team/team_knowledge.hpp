#pragma once
// What one robot knows about the team: its own observations merged with every team message it hears,
// facts kept with the cycle they were observed in (so ages stay exact across relays), a leader election
// and the next message to Say. Call order each cycle t: hear() every Message of the Measures of t,
// observe(t), then outgoing(t) -- the text is heard by the others in their Measures of t+1.
// Ages are exact because the sequence number is the sender's cycle and all robots share the simulator's
// Time; the leader election relies on that (every robot computes the same entry cycles), and is sticky:
// a leader that leaves the ground stays leader. Entry ages saturate at MaxFactAge (4095 cycles).
#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "tbots/core/result.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/core/vec2.hpp"
#include "tbots/team/team_message.hpp"
#include "tbots/team/triangulation.hpp"

namespace tbots::team {

struct TeamConfig {
  int own_slot = 1;                  ///< this robot's grid slot, 1..team_size
  int team_size = 5;                 ///< the team is slots 1..team_size ("all on ground" means all of them)
  int max_sightings = 8;             ///< distinct beacon sightings kept for triangulation
  double sighting_separation = 1.0;  ///< side of the grid cells (units) that count as one place: fresher wins
  int ground_report_fresh = 30;      ///< cycles an on-ground report stays current
  int max_hop_delay = 20;            ///< a sequence implying a longer (or zero) delay is taken as 1 cycle
  TriangulationConfig triangulation;  ///< used by beacon_estimate()
  /// own_slot in 1..team_size, team_size in 1..MaxSlot, max_sightings in 1..64, separation >= 0,
  /// ground_report_fresh in 1..MaxGroundReportAge, max_hop_delay >= 1.
  [[nodiscard]] Status validate() const;
};

/// What the robot itself sensed this cycle.
struct SelfObservation {
  Vec2 position;  ///< GPS frame
  std::optional<double> heading_rad;
  TeamMode mode = TeamMode::Quest;                ///< the robot's FSM state
  std::optional<Bearing> beacon;                  ///< a beacon sighting (place + absolute direction), if any
  std::optional<double> filtered_beacon_dir_rad;  ///< the FSM's filtered absolute direction to the beacon
  bool on_ground = false;                         ///< the ground sensor reads the target area
};

/// A sighting as stored: observed_at is in this robot's cycles.
struct KnownSighting {
  Vec2 position;
  double dir_rad = 0.0;
  Tick observed_at = 0;
  int source_slot = 1;
};

struct KnownGround {
  Vec2 position;
  Tick observed_at = 0;
  int source_slot = 1;
  int fixes = 1;
};

/// The last message heard directly from a teammate.
struct TeammateInfo {
  Tick heard_at = 0;  ///< cycle of the sender's Measures the message was built in
  Vec2 position;
  std::optional<double> heading_rad;
  TeamMode mode = TeamMode::Quest;
  bool on_ground = false;
  bool all_on_ground = false;
  std::optional<int> leader_slot;
  std::optional<double> beacon_dir_rad;
  /// Per axis: the frame offset its own border hints give (TeamMessage::frame_offset).
  std::array<std::optional<double>, 2> frame_offset{};
};

/// A stretch of wall a teammate found (its own sensors), as heard.
struct HeardWallRun {
  WallRun run;
  int source_slot = 1;
};

/// Counters of what hear() did (for logs and tests).
struct HearStats {
  int accepted = 0;
  int rejected = 0;    ///< undecodable or From mismatch
  int own_echoes = 0;  ///< our own message heard back (ignored)
  int clock_mismatches = 0;
};

class TeamKnowledge {
 public:
  /// Precondition: config.validate() is ok.
  explicit TeamKnowledge(TeamConfig config);

  /// Merges one Message heard in the Measures of cycle now. Errors: undecodable text, sender != from.
  Status hear(int from_slot, std::string_view text, Tick now);
  /// Same, for an already decoded message.
  Status hear(int from_slot, const TeamMessage& message, Tick now);
  /// Records this cycle's own observation (position, mode, sighting, ground) and ages the facts.
  void observe(const SelfObservation& self, Tick now);
  /// The position this robot's message of cycle `at` carries, as teammates decode it (quantised): known for
  /// the last two cycles observed.
  [[nodiscard]] std::optional<Vec2> said_position(Tick at) const;
  /// The message to Say at cycle now (best facts with their ages at now).
  [[nodiscard]] TeamMessage outgoing(Tick now) const;
  /// encode(outgoing(now)).
  [[nodiscard]] std::string outgoing_text(Tick now) const;
  /// The wall runs the next outgoing messages carry (the first MaxWallRunsPerMessage), until set again.
  void set_outgoing_walls(std::span<const WallRun> runs);
  /// The wall runs heard from teammates since forget_heard_walls(), in the order heard (the caller maps them).
  [[nodiscard]] std::span<const HeardWallRun> heard_walls() const { return heard_walls_; }
  void forget_heard_walls() { heard_walls_.clear(); }
  /// The box the next outgoing messages carry as `seen` (nullopt: none), until set again.
  void set_outgoing_seen(const std::optional<SeenBox>& box) { outgoing_seen_ = box; }
  /// The union of every `seen` box heard from teammates (nullopt before the first).
  [[nodiscard]] const std::optional<SeenBox>& heard_seen() const { return heard_seen_; }
  /// The frame offsets the next outgoing messages carry (per axis, nullopt: none), until set again.
  void set_outgoing_frame(const std::array<std::optional<double>, 2>& offsets) { outgoing_frame_ = offsets; }

  /// Distinct sightings, freshest first.
  [[nodiscard]] std::vector<KnownSighting> sightings() const;
  /// Least-squares beacon position from the stored sightings.
  [[nodiscard]] Result<BeaconEstimate> beacon_estimate() const;
  /// Best known location of the target area (more fixes first, then fresher); a given one (give_ground)
  /// before any other.
  [[nodiscard]] std::optional<KnownGround> ground() const;
  /// The target area's location handed in from outside the team, as if known exactly (MaxGroundFixes, from
  /// this robot, observed at `now`): a diagnostic that measures the team with the search taken out
  /// (tbots-trial --know-target). The robots never get one in a match.
  void give_ground(Vec2 position, Tick now) {
    given_ground_ = KnownGround{position, now, config_.own_slot, MaxGroundFixes};
  }
  /// Elected leader's slot: the earliest robot to enter the ground, ties to the lowest slot.
  [[nodiscard]] std::optional<int> leader() const;
  /// True if this robot is the leader.
  [[nodiscard]] bool is_leader() const { return leader() == config_.own_slot; }
  /// Every teammate heard within ground_report_fresh cycles names the same leader as we do, and all were
  /// heard.
  [[nodiscard]] bool leader_agreed(Tick now) const;
  /// slot is known on the ground by a report at most ground_report_fresh cycles old.
  [[nodiscard]] bool on_ground(int slot, Tick now) const;
  /// Every slot 1..team_size is known on the ground (fresh reports).
  [[nodiscard]] bool all_on_ground(Tick now) const;
  /// Cycle of the freshest news about slot (its own message, or a report relayed by others), if any.
  [[nodiscard]] std::optional<Tick> last_news_at(int slot) const;
  /// Slot k (bit k-1) is known to know the beacon / the ground.
  [[nodiscard]] std::uint16_t knows_beacon_mask() const;
  [[nodiscard]] std::uint16_t knows_ground_mask() const;
  /// Last direct message of a teammate, if ever heard.
  [[nodiscard]] const std::optional<TeammateInfo>& teammate(int slot) const;
  /// The same if heard within max_age cycles of now; null for this robot's own slot, and for a teammate
  /// never heard or not heard lately.
  [[nodiscard]] const TeammateInfo* heard_within(int slot, Tick now, Tick max_age) const;
  [[nodiscard]] const HearStats& stats() const { return stats_; }
  [[nodiscard]] const TeamConfig& config() const { return config_; }

 private:
  struct Report {
    bool on_ground = false;
    Tick observed_at = 0;
  };
  struct LeaderKey {
    Tick entered_at = 0;
    int slot = 0;
    bool operator<(const LeaderKey& o) const {
      return entered_at != o.entered_at ? entered_at < o.entered_at : slot < o.slot;
    }
  };

  void merge_sighting(const KnownSighting& s);
  void merge_ground(const KnownGround& g);
  void merge_leader(LeaderKey key);
  void merge_report(int slot, Report r);
  [[nodiscard]] std::optional<KnownGround> own_ground() const;

  TeamConfig config_;
  SelfObservation self_;
  std::array<std::optional<std::pair<Tick, Vec2>>, 2> said_positions_{};  // by cycle parity
  std::vector<KnownSighting> sightings_;
  std::optional<KnownGround> heard_ground_;
  std::optional<KnownGround> given_ground_;
  Vec2 own_ground_sum_;
  int own_ground_count_ = 0;
  Tick own_ground_at_ = 0;
  std::optional<LeaderKey> leader_;
  std::optional<Tick> own_entry_;
  std::array<std::optional<Report>, MaxSlot> reports_{};
  std::uint16_t knows_beacon_ = 0;
  std::uint16_t knows_ground_ = 0;
  std::array<std::optional<TeammateInfo>, MaxSlot> teammates_{};
  std::vector<WallRun> outgoing_walls_;
  std::vector<HeardWallRun> heard_walls_;
  std::optional<SeenBox> outgoing_seen_;
  std::optional<SeenBox> heard_seen_;
  std::array<std::optional<double>, 2> outgoing_frame_{};
  TeamMessage scratch_;  // decoded into by hear(text): its vectors are reused
  HearStats stats_;
};

}  // namespace tbots::team
