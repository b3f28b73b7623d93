#pragma once
// Motion prediction of the other robot (paper IV-B, Algorithm 4): time-stamped sightings, the
// shape of the recent track (line, sharp turn, circular motion, each left or right), and the point
// a distance d_prediction ahead along that shape.

#include <deque>
#include <optional>
#include <string_view>
#include <vector>

#include "common/geometry.hpp"

namespace pe::behaviour {

struct Sighting {
  double t_s = 0.0;  // sensor time [s]
  Vec2 position = Vec2::Zero();
};

// Sightings in time order. Keeps those within keep_s of the newest; a sighting not newer than the
// last one is ignored (a resent frame).
class SightingTrack {
 public:
  explicit SightingTrack(double keep_s = 10.0) : keep_s_(keep_s) {}

  void Add(double t_s, const Vec2& position);
  void Clear() { points_.clear(); }

  bool empty() const { return points_.empty(); }
  std::size_t size() const { return points_.size(); }
  const Sighting& last() const { return points_.back(); }
  const std::deque<Sighting>& points() const { return points_; }
  // Sightings with t in [t_end - window_s, t_end], oldest first.
  std::vector<Sighting> Window(double t_end_s, double window_s) const;

 private:
  double keep_s_;
  std::deque<Sighting> points_;
};

// Algorithm 4 step 2: velocity at each sighting (central differences, one-sided at the ends).
std::vector<Vec2> EstimateVelocities(const std::vector<Sighting>& track);

enum class MotionPattern {
  kUnknown,     // no sighting
  kStationary,  // moved less than the stationary threshold over the window
  kLine,
  kTurnLeft,  // sharp turn: two straight legs meeting at a corner
  kTurnRight,
  kCircleLeft,  // circular motion (many small turns), counter-clockwise
  kCircleRight,
};
std::string_view PatternName(MotionPattern pattern);  // "line", "turn_left", "circle_right", ...

struct LineFit {
  Vec2 point = Vec2::Zero();  // centroid
  Vec2 dir = Vec2::UnitX();   // unit, oriented along the motion
  double rss = 0.0;           // sum of squared orthogonal residuals [m^2]
};
// Total least squares line; dir oriented from the first point towards the last.
LineFit FitLine(const std::vector<Vec2>& pts);

struct CircleFit {
  Vec2 centre = Vec2::Zero();
  double radius_m = 0.0;
  double rss = 0.0;  // sum of squared radial residuals [m^2]
  bool ok = false;   // false for (near-)collinear points
};
// Taubin's algebraic circle fit (G. Taubin 1991, Newton iteration as in N. Chernov's
// "Circular and Linear Regression", 2010). Unlike Kasa's fit it is not biased towards small
// circles on short arcs.
CircleFit FitCircleTaubin(const std::vector<Vec2>& pts);

// Settings of classification and extrapolation.
struct PredictionSettings {
  double window_s = 2.0;  // (0, 30] delta t: the track window (now - delta t .. now)
  // (0, 10] d_prediction_min = perceived speed x this time (docs/DESIGN.md section 10: 1 s).
  double min_time_s = 1.0;
  // (0, 1] residual floor per point [m]: below it, fits count as equally good (no noise).
  double noise_floor_m = 0.005;
  // (0, 180] a circle must sweep at least this arc over the window [deg] and a sharp turn must
  // turn at least this much, else the track is a line.
  double min_arc_deg = 20.0;
  double min_turn_deg = 20.0;
  double max_radius_m = 20.0;  // (0, 1000] circles larger than this are lines
  double stationary_m = 0.05;  // (0, 1] moved less than this over the window: stationary
  int min_leg_points = 3;      // [2, 100] points on each leg of a sharp turn
};

// The shape the recent track was matched to, positioned at the last sighting.
struct MotionModel {
  MotionPattern pattern = MotionPattern::kUnknown;
  Vec2 last = Vec2::Zero();      // the last sighting, projected onto the shape
  Vec2 heading = Vec2::UnitX();  // unit direction of motion at `last`
  double speed_mps = 0.0;        // perceived speed: length along the shape / time spanned
  Vec2 centre = Vec2::Zero();    // circle only
  double radius_m = 0.0;         // circle only
  Vec2 corner = Vec2::Zero();    // sharp turn only
  double turn_rad = 0.0;         // sharp turn: signed heading change at the corner (left > 0)
  double t_last_s = 0.0;         // time of the last sighting

  // The point a distance d_m ahead of `last` along the shape: a circle continues around its
  // centre, a line and the leg after a sharp turn continue straight; stationary stays.
  Vec2 PointAhead(double d_m) const;
};

// Algorithm 4, step 4: classifies the window [t_last - window_s, t_last] of the track by
// comparing the fits' Bayesian information criterion n*ln(RSS/n) + k*ln(n) (line k = 2, circle
// k = 3, sharp turn k = 5: two lines and the corner's index), with RSS floored at
// n * noise_floor_m^2, then checks the shape's size (arc, turn angle, radius) against the
// settings. kUnknown for an empty track; one sighting is stationary.
MotionModel ClassifyTrack(const SightingTrack& track, const PredictionSettings& settings);

// Where to head to intercept (#14): the first point along the predicted shape that the pursuer,
// driving straight at its own speed from `pursuer`, reaches no later than the evader does,
// searched every 0.05 s up to horizon_s ahead (the point at the horizon when none). The evader is
// taken to have kept to its shape since the last sighting (now_s - t_last_s).
Vec2 InterceptPoint(const MotionModel& model, const Vec2& pursuer, double pursuer_speed_mps,
                    double now_s, double horizon_s = 5.0);

// d_prediction = max(d_evader / 2, d_prediction_min), d_prediction_min = speed x min_time_s.
double PredictionDistance(double d_evader_m, double speed_mps, double min_time_s);

struct Prediction {
  Vec2 point = Vec2::Zero();
  MotionPattern pattern = MotionPattern::kUnknown;
  double distance_m = 0.0;  // d_prediction used
  double speed_mps = 0.0;   // perceived speed along the shape (0 when stationary)
};

// Algorithm 4, steps 5-6: the point d_prediction ahead along the classified shape, where
// d_evader is the observer's distance to the last sighting. nullopt for an empty track.
std::optional<Prediction> PredictMotion(const SightingTrack& track, const Vec2& observer,
                                        const PredictionSettings& settings);

}  // namespace pe::behaviour
