#pragma once
// Evade's hiding point (paper V; docs/DESIGN.md section 10): the seed least visible from where the
// pursuer can be, not from everywhere. The watch points are the pursuer's last seen position and a
// ring round it as far as it can have gone since (its reach); a seed's score is the weight of the
// watch points it has a line of sight to within the vision range, plus its plain visibility scaled
// below 1 to break ties (SmartSeedingScore, minimised here). Seeds within 30 degrees of the way
// from the evader to the pursuer's last seen position are left out: hiding there means running
// at it.

#include <optional>
#include <random>

#include "agent/behaviour/smart_seeding.hpp"
#include "agent/behaviour/visibility.hpp"

namespace pe::behaviour {

struct HidingSettings {
  int ring_points = 8;                        // [0, 64] watch points round the last sighting
  double min_reach_m = 30 * kMetresPerInch;   // (0, 10] the ring's radius right after sight
  double max_reach_m = 240 * kMetresPerInch;  // (0, 100] and at most (the vision range)
};

// The pursuer's watch points for a reach of reach_m (clamped to the settings' range).
WatchPoints ThreatWatchPoints(const VisibilityField& field, const Vec2& threat, double reach_m,
                              const HidingSettings& hiding);

// Among seeds drawn as MinVisibility draws them (uniform, or within radius_m of `here` when
// radius_m > 0), the one with the lowest SmartSeedingScore against `watch`; nullopt when no
// candidate is left. Seeds in a cone towards the threat never count. Among seeds that see as few
// watch points (the score's whole part), those away from the threat (beyond the evader, seen from
// it) that the evader reaches first win: nearer to `here` than to the threat less threat_reach_m
// (how far the pursuer can have gone since it was seen, at the same speed). A hiding point off to
// the pursuer's side sent the evader back the way it came, and flee, seeing the pursuer again,
// turned it round once more (seen: evaders flipping between flee and evade at one spot until the
// stuck detector fired). Among those, seeds ahead of the evader (in the half-plane its `forward`
// unit vector points into, when given) win next: a hiding point behind a fleeing evader that is
// no better hidden only costs a turn round, and flee turned it back when the pursuer came into
// sight again.
std::optional<VisibilityChoice> LeastVisibleFrom(const VisibilityField& field,
                                                 const SeedCandidates& candidates,
                                                 const SeedSettings& settings,
                                                 const WatchPoints& watch, const Vec2& here,
                                                 const Vec2& threat, std::mt19937_64& rng,
                                                 double radius_m = 0.0, double threat_reach_m = 0.0,
                                                 const std::optional<Vec2>& forward = std::nullopt);

}  // namespace pe::behaviour
