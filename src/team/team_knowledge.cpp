#include "tbots/team/team_knowledge.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>

namespace tbots::team {
namespace {

std::uint16_t bit(int slot) {
  return static_cast<std::uint16_t>(1U << static_cast<unsigned>(slot - 1));
}
std::size_t idx(int slot) {
  return static_cast<std::size_t>(slot - 1);
}
int age_at(Tick now, Tick at) {
  return static_cast<int>(std::clamp<Tick>(now - at, 0, MaxFactAge));
}

// Sightings freshest first; ties broken by source slot then place, so every robot orders alike.
bool fresher(const KnownSighting& a, const KnownSighting& b) {
  if (a.observed_at != b.observed_at) return a.observed_at > b.observed_at;
  if (a.source_slot != b.source_slot) return a.source_slot < b.source_slot;
  if (a.position.x != b.position.x) return a.position.x < b.position.x;
  return a.position.y < b.position.y;
}

// A ground estimate averaging more readings is better; among equals the fresher.
bool better(const KnownGround& a, const KnownGround& b) {
  if (a.fixes != b.fixes) return a.fixes > b.fixes;
  return a.observed_at > b.observed_at;
}

}  // namespace

Status TeamConfig::validate() const {
  const auto bad = [](std::string what) { return Status(Error{"team config", std::move(what)}); };
  if (team_size < 1 || team_size > MaxSlot) return bad("team_size must be in 1.." + std::to_string(MaxSlot));
  if (own_slot < 1 || own_slot > team_size) return bad("own_slot must be in 1..team_size");
  if (max_sightings < 1 || max_sightings > 64) return bad("max_sightings must be in 1..64");
  if (!(sighting_separation >= 0.0)) return bad("sighting_separation must be >= 0");
  if (ground_report_fresh < 1 || ground_report_fresh > MaxGroundReportAge) {
    return bad("ground_report_fresh must be in 1.." + std::to_string(MaxGroundReportAge));
  }
  if (max_hop_delay < 1) return bad("max_hop_delay must be >= 1");
  return ok_status();
}

TeamKnowledge::TeamKnowledge(TeamConfig config) : config_(config) {
  assert(config_.validate().ok() && "TeamKnowledge: invalid TeamConfig");
}

Status TeamKnowledge::hear(int from_slot, std::string_view text, Tick now) {
  if (Status decoded = decode_into(text, scratch_); !decoded.ok()) {
    ++stats_.rejected;
    return decoded;
  }
  return hear(from_slot, scratch_, now);
}

Status TeamKnowledge::hear(int from_slot, const TeamMessage& m, Tick now) {
  if (m.sender_slot != from_slot) {
    ++stats_.rejected;
    return Error{"team message",
                 "sender slot " + std::to_string(m.sender_slot) + " heard From " + std::to_string(from_slot)};
  }
  if (from_slot < 1 || from_slot > config_.team_size) {
    ++stats_.rejected;
    return Error{"team message", "sender slot " + std::to_string(from_slot) + " is not in the team"};
  }
  if (from_slot == config_.own_slot) {
    ++stats_.own_echoes;
    return ok_status();
  }
  ++stats_.accepted;
  // The sequence is the sender's cycle (all robots share the simulator's Time), so the delay is exact;
  // a wild value means the sender's clock is not ours and one cycle is the best guess.
  Tick delay = ((now - m.sequence) % SequenceModulo + SequenceModulo) % SequenceModulo;
  if (delay < 1 || delay > config_.max_hop_delay) {
    ++stats_.clock_mismatches;
    delay = 1;
  }
  const Tick sent_at = now - delay;

  TeammateInfo& t = teammates_[idx(from_slot)].emplace();
  t.heard_at = sent_at;
  t.position = m.position;
  t.heading_rad = m.heading_rad;
  t.mode = m.mode;
  t.on_ground = m.on_ground;
  t.all_on_ground = m.all_on_ground;
  t.leader_slot = m.leader ? std::optional<int>(m.leader->slot) : std::nullopt;
  t.beacon_dir_rad = m.beacon_dir_rad;
  t.frame_offset = m.frame_offset;

  for (const BeaconSighting& s : m.sightings) {
    merge_sighting(KnownSighting{s.position, s.dir_rad, sent_at - s.age_cycles, s.source_slot});
  }
  if (m.ground && m.ground->source_slot != config_.own_slot) {
    merge_ground(KnownGround{m.ground->position, sent_at - m.ground->age_cycles, m.ground->source_slot,
                             m.ground->fixes});
  }
  if (m.leader) merge_leader(LeaderKey{sent_at - m.leader->entry_age_cycles, m.leader->slot});
  merge_report(from_slot, Report{m.on_ground, sent_at});
  for (int k = 1; k <= MaxSlot; ++k) {
    const auto& r = m.ground_table[idx(k)];
    if (r && k != from_slot && k != config_.own_slot)
      merge_report(k, Report{r->on_ground, sent_at - r->age_cycles});
  }
  const auto team_bits = static_cast<std::uint16_t>((1U << static_cast<unsigned>(config_.team_size)) - 1U);
  knows_beacon_ = static_cast<std::uint16_t>(knows_beacon_ | (m.knows_beacon_mask & team_bits));
  knows_ground_ = static_cast<std::uint16_t>(knows_ground_ | (m.knows_ground_mask & team_bits));
  if (!m.sightings.empty()) knows_beacon_ = static_cast<std::uint16_t>(knows_beacon_ | bit(from_slot));
  if (m.ground) knows_ground_ = static_cast<std::uint16_t>(knows_ground_ | bit(from_slot));
  for (const WallRun& run : m.walls) heard_walls_.push_back(HeardWallRun{run, from_slot});
  if (m.seen) {
    if (!heard_seen_) {
      heard_seen_ = m.seen;
    } else {
      heard_seen_->min = {std::min(heard_seen_->min.x, m.seen->min.x),
                          std::min(heard_seen_->min.y, m.seen->min.y)};
      heard_seen_->max = {std::max(heard_seen_->max.x, m.seen->max.x),
                          std::max(heard_seen_->max.y, m.seen->max.y)};
    }
  }
  return ok_status();
}

void TeamKnowledge::set_outgoing_walls(std::span<const WallRun> runs) {
  const std::size_t n = std::min(runs.size(), static_cast<std::size_t>(MaxWallRunsPerMessage));
  outgoing_walls_.assign(runs.begin(), runs.begin() + static_cast<std::ptrdiff_t>(n));
}

void TeamKnowledge::observe(const SelfObservation& self, Tick now) {
  self_ = self;
  said_positions_[static_cast<std::size_t>(now & 1)] = std::pair{now, quantise_position(self.position)};
  if (self.beacon) {
    // Stored as the codec carries it, so our copy and the copies relayed back to us fall in the same place.
    const Vec2 from = quantise_position(self.beacon->from);
    merge_sighting(KnownSighting{from, quantise_angle(self.beacon->dir_rad), now, config_.own_slot});
  }
  if (self.on_ground) {
    own_ground_sum_ += self.position;
    ++own_ground_count_;
    own_ground_at_ = now;
    if (!own_entry_) {
      own_entry_ = now;
      merge_leader(LeaderKey{now, config_.own_slot});
    }
  }
  reports_[idx(config_.own_slot)] = Report{self.on_ground, now};
  // The beacon does not move, but a sighting older than a message can say is no longer worth its place.
  std::erase_if(sightings_, [&](const KnownSighting& s) { return now - s.observed_at > MaxFactAge; });
}

void TeamKnowledge::merge_sighting(const KnownSighting& s) {
  // Places are cells of side sighting_separation: one sighting per cell, the fresher wins. Cells (rather
  // than "closer than") keep a moving robot's sightings apart instead of sliding one along its path.
  const double sep = config_.sighting_separation;
  const auto same_place = [sep](Vec2 a, Vec2 b) {
    if (sep <= 0.0) return a == b;
    return std::floor(a.x / sep) == std::floor(b.x / sep) && std::floor(a.y / sep) == std::floor(b.y / sep);
  };
  for (KnownSighting& k : sightings_) {
    if (same_place(k.position, s.position)) {
      if (s.observed_at > k.observed_at) k = s;
      return;
    }
  }
  sightings_.push_back(s);
  if (sightings_.size() <= static_cast<std::size_t>(config_.max_sightings)) return;
  // Full: drop the older of the two closest sightings, which keeps the places spread for triangulation.
  std::size_t drop = 0;
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < sightings_.size(); ++i) {
    for (std::size_t j = i + 1; j < sightings_.size(); ++j) {
      const double d = distance(sightings_[i].position, sightings_[j].position);
      if (d < closest) {
        closest = d;
        drop = fresher(sightings_[i], sightings_[j]) ? j : i;
      }
    }
  }
  sightings_.erase(sightings_.begin() + static_cast<std::ptrdiff_t>(drop));
}

void TeamKnowledge::merge_ground(const KnownGround& g) {
  if (!heard_ground_ || better(g, *heard_ground_)) heard_ground_ = g;
}

void TeamKnowledge::merge_leader(LeaderKey key) {
  if (key.slot < 1 || key.slot > config_.team_size) return;
  if (!leader_ || key < *leader_) leader_ = key;
}

void TeamKnowledge::merge_report(int slot, Report r) {
  if (slot < 1 || slot > config_.team_size) return;
  auto& cur = reports_[idx(slot)];
  if (!cur || r.observed_at > cur->observed_at) cur = r;
}

std::optional<KnownGround> TeamKnowledge::own_ground() const {
  if (own_ground_count_ == 0) return std::nullopt;
  return KnownGround{own_ground_sum_ / own_ground_count_, own_ground_at_, config_.own_slot,
                     std::min(own_ground_count_, MaxGroundFixes)};
}

std::vector<KnownSighting> TeamKnowledge::sightings() const {
  std::vector<KnownSighting> out = sightings_;
  std::sort(out.begin(), out.end(), fresher);
  return out;
}

Result<BeaconEstimate> TeamKnowledge::beacon_estimate() const {
  std::vector<Bearing> lines;
  lines.reserve(sightings_.size());
  for (const KnownSighting& s : sightings_) lines.push_back(Bearing{s.position, s.dir_rad});
  return triangulate(lines, config_.triangulation);
}

std::optional<KnownGround> TeamKnowledge::ground() const {
  if (given_ground_) return given_ground_;
  const auto own = own_ground();
  if (!own) return heard_ground_;
  if (!heard_ground_) return own;
  return better(*heard_ground_, *own) ? heard_ground_ : own;
}

std::optional<int> TeamKnowledge::leader() const {
  if (!leader_) return std::nullopt;
  return leader_->slot;
}

bool TeamKnowledge::leader_agreed(Tick now) const {
  const auto mine = leader();
  if (!mine) return false;
  for (int k = 1; k <= config_.team_size; ++k) {
    if (k == config_.own_slot) continue;
    const auto& t = teammates_[idx(k)];
    if (t && now - t->heard_at <= config_.ground_report_fresh && t->leader_slot != mine) return false;
  }
  return true;
}

bool TeamKnowledge::on_ground(int slot, Tick now) const {
  if (slot < 1 || slot > config_.team_size) return false;
  const auto& r = reports_[idx(slot)];
  return r && r->on_ground && now - r->observed_at <= config_.ground_report_fresh;
}

bool TeamKnowledge::all_on_ground(Tick now) const {
  for (int k = 1; k <= config_.team_size; ++k) {
    if (!on_ground(k, now)) return false;
  }
  return true;
}

std::optional<Tick> TeamKnowledge::last_news_at(int slot) const {
  if (slot < 1 || slot > config_.team_size) return std::nullopt;
  const auto& r = reports_[idx(slot)];
  if (!r) return std::nullopt;
  return r->observed_at;
}

std::uint16_t TeamKnowledge::knows_beacon_mask() const {
  return sightings_.empty() ? knows_beacon_
                            : static_cast<std::uint16_t>(knows_beacon_ | bit(config_.own_slot));
}

std::uint16_t TeamKnowledge::knows_ground_mask() const {
  return ground() ? static_cast<std::uint16_t>(knows_ground_ | bit(config_.own_slot)) : knows_ground_;
}

const std::optional<TeammateInfo>& TeamKnowledge::teammate(int slot) const {
  assert(slot >= 1 && slot <= MaxSlot);
  return teammates_[idx(slot)];
}

const TeammateInfo* TeamKnowledge::heard_within(int slot, Tick now, Tick max_age) const {
  const auto& mate = teammate(slot);
  if (slot == config_.own_slot || !mate || now - mate->heard_at > max_age) return nullptr;
  return &*mate;
}

std::optional<Vec2> TeamKnowledge::said_position(Tick at) const {
  const auto& said = said_positions_[static_cast<std::size_t>(at & 1)];
  if (!said || said->first != at) return std::nullopt;
  return said->second;
}

TeamMessage TeamKnowledge::outgoing(Tick now) const {
  TeamMessage m;
  m.sender_slot = config_.own_slot;
  m.sequence = static_cast<int>(((now % SequenceModulo) + SequenceModulo) % SequenceModulo);
  m.mode = self_.mode;
  m.on_ground = self_.on_ground;
  m.all_on_ground = all_on_ground(now);
  m.position = self_.position;
  m.heading_rad = self_.heading_rad;
  // The freshest sighting first (it travels one hop per cycle); the second place rotates through the
  // others so every stored sighting reaches the team for triangulation.
  const std::vector<KnownSighting> sorted = sightings();
  const auto to_msg = [&](const KnownSighting& s) {
    return BeaconSighting{s.position, s.dir_rad, age_at(now, s.observed_at), s.source_slot};
  };
  if (!sorted.empty()) m.sightings.push_back(to_msg(sorted.front()));
  if (sorted.size() > 1) {
    const auto others = static_cast<Tick>(sorted.size() - 1);
    m.sightings.push_back(to_msg(sorted[static_cast<std::size_t>(1 + ((now % others) + others) % others)]));
  }
  if (const auto g = ground()) {
    m.ground = GroundFix{g->position, age_at(now, g->observed_at), g->source_slot, g->fixes};
  }
  m.beacon_dir_rad = self_.filtered_beacon_dir_rad;
  if (leader_) m.leader = LeaderClaim{leader_->slot, age_at(now, leader_->entered_at)};
  m.knows_beacon_mask = knows_beacon_mask();
  m.knows_ground_mask = knows_ground_mask();
  for (int k = 1; k <= config_.team_size; ++k) {
    const auto& r = reports_[idx(k)];
    if (r && now - r->observed_at <= MaxGroundReportAge) {
      m.ground_table[idx(k)] =
          GroundReport{r->on_ground, static_cast<int>(std::max<Tick>(0, now - r->observed_at))};
    }
  }
  m.walls = outgoing_walls_;
  m.seen = outgoing_seen_;
  m.frame_offset = outgoing_frame_;
  return m;
}

std::string TeamKnowledge::outgoing_text(Tick now) const {
  return encode(outgoing(now));
}

}  // namespace tbots::team
