// Motion prediction (Algorithm 4): classification of synthetic tracks with and without noise,
// the d_prediction formula, and where the predicted point lands.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "agent/behaviour/prediction.hpp"

namespace pe::behaviour {
namespace {

constexpr double kIn = kMetresPerInch;
constexpr double kSpeed = 30 * kIn;  // the evader's 30 in/s
constexpr double kRate = 20.0;       // sightings per second

// A path given by arc length: position at distance s travelled.
using Path = std::function<Vec2(double)>;

Path StraightPath(Vec2 start, double heading) {
  return [=](double s) { return Vec2(start + s * Vec2(std::cos(heading), std::sin(heading))); };
}

// Circle of radius r through `start` with initial heading; left = counter-clockwise.
Path CirclePath(Vec2 start, double heading, double r, bool left) {
  const double sign = left ? 1.0 : -1.0;
  const Vec2 normal(-std::sin(heading) * sign, std::cos(heading) * sign);
  const Vec2 centre = start + r * normal;
  return [=](double s) {
    const double a0 = std::atan2(start.y() - centre.y(), start.x() - centre.x());
    const double a = a0 + sign * s / r;
    return Vec2(centre + r * Vec2(std::cos(a), std::sin(a)));
  };
}

// Straight for `corner_s`, then turn by turn_rad on the spot, then straight.
Path TurnPath(Vec2 start, double heading, double corner_s, double turn_rad) {
  return [=](double s) {
    const Vec2 d1(std::cos(heading), std::sin(heading));
    if (s <= corner_s) return Vec2(start + s * d1);
    const Vec2 d2(std::cos(heading + turn_rad), std::sin(heading + turn_rad));
    return Vec2(start + corner_s * d1 + (s - corner_s) * d2);
  };
}

// Sightings at kRate over `duration_s` at kSpeed, with Gaussian noise of sigma_m per axis.
SightingTrack Sample(const Path& path, double duration_s, double sigma_m, std::mt19937_64& rng) {
  SightingTrack track;
  std::normal_distribution<double> noise(0.0, sigma_m);
  const int n = static_cast<int>(duration_s * kRate);
  for (int i = 0; i <= n; ++i) {
    const double t = i / kRate;
    Vec2 p = path(kSpeed * t);
    if (sigma_m > 0.0) p += Vec2(noise(rng), noise(rng));
    track.Add(t, p);
  }
  return track;
}

struct Case {
  const char* name;
  MotionPattern expected;
  std::function<Path(std::mt19937_64&)> make;
};

std::vector<Case> Cases() {
  const auto u = [](std::mt19937_64& rng, double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  const double duration_s = 2.0;
  const double window_len = kSpeed * duration_s;
  return {
      {"straight", MotionPattern::kLine,
       [=](std::mt19937_64& rng) {
         return StraightPath({3, 3}, u(rng, -kPi, kPi));
       }},
      {"circle_left", MotionPattern::kCircleLeft,
       [=](std::mt19937_64& rng) {
         return CirclePath({3, 3}, u(rng, -kPi, kPi), u(rng, 30, 50) * kIn, true);
       }},
      {"circle_right", MotionPattern::kCircleRight,
       [=](std::mt19937_64& rng) {
         return CirclePath({3, 3}, u(rng, -kPi, kPi), u(rng, 30, 50) * kIn, false);
       }},
      {"turn_left", MotionPattern::kTurnLeft,
       [=](std::mt19937_64& rng) {
         return TurnPath({3, 3}, u(rng, -kPi, kPi), u(rng, 0.3, 0.7) * window_len,
                         DegToRad(u(rng, 60, 120)));
       }},
      {"turn_right", MotionPattern::kTurnRight,
       [=](std::mt19937_64& rng) {
         return TurnPath({3, 3}, u(rng, -kPi, kPi), u(rng, 0.3, 0.7) * window_len,
                         -DegToRad(u(rng, 60, 120)));
       }},
  };
}

TEST(PredictionTest, ClassifiesNoisyTracksAtLeast95PercentRight) {
  const PredictionSettings settings;
  constexpr int kTrials = 400;
  for (const Case& c : Cases()) {
    std::mt19937_64 rng(12345);
    int right = 0;
    for (int i = 0; i < kTrials; ++i) {
      const SightingTrack track = Sample(c.make(rng), 2.0, 1.0 * kIn, rng);
      if (ClassifyTrack(track, settings).pattern == c.expected) ++right;
    }
    EXPECT_GE(right, 0.95 * kTrials) << c.name << ": " << right << " of " << kTrials;
    std::printf("%-13s %d of %d right\n", c.name, right, kTrials);
  }
}

TEST(PredictionTest, ClassifiesNoiseFreeTracksExactly) {
  const PredictionSettings settings;
  for (const Case& c : Cases()) {
    std::mt19937_64 rng(7);
    for (int i = 0; i < 50; ++i) {
      const SightingTrack track = Sample(c.make(rng), 2.0, 0.0, rng);
      EXPECT_EQ(ClassifyTrack(track, settings).pattern, c.expected) << c.name << " trial " << i;
    }
  }
}

TEST(PredictionTest, NoiseFreePredictionIsWithin12InchesOfWhereTheTargetGets) {
  const PredictionSettings settings;
  for (const Case& c : Cases()) {
    std::mt19937_64 rng(99);
    for (int i = 0; i < 50; ++i) {
      const Path path = c.make(rng);
      const SightingTrack track = Sample(path, 2.0, 0.0, rng);
      const double s_last = kSpeed * track.last().t_s;
      for (const double d_evader_in : {20.0, 100.0, 200.0}) {
        const Vec2 observer = track.last().position + Vec2(d_evader_in * kIn, 0.0);
        const auto p = PredictMotion(track, observer, settings);
        ASSERT_TRUE(p.has_value());
        // The target gets d_prediction further along its own path.
        const Vec2 truth = path(s_last + p->distance_m);
        EXPECT_LT((p->point - truth).norm(), 12 * kIn)
            << c.name << " trial " << i << " d_evader " << d_evader_in << " in";
      }
    }
  }
}

TEST(PredictionTest, PredictionDistanceIsHalfTheRangeOrTheSpeedTimesMinTime) {
  EXPECT_DOUBLE_EQ(PredictionDistance(4.0, 0.762, 1.0), 2.0);    // far: half the distance
  EXPECT_DOUBLE_EQ(PredictionDistance(0.5, 0.762, 1.0), 0.762);  // near: speed x 1 s
  EXPECT_DOUBLE_EQ(PredictionDistance(0.5, 0.762, 2.0), 1.524);
  EXPECT_DOUBLE_EQ(PredictionDistance(0.0, 0.0, 1.0), 0.0);
}

TEST(PredictionTest, PredictMotionUsesTheFormulaWithThePerceivedSpeed) {
  std::mt19937_64 rng(1);
  const SightingTrack track = Sample(StraightPath({1, 1}, 0.0), 2.0, 0.0, rng);
  const PredictionSettings settings;
  // Near: d_prediction_min = 30 in/s x 1 s.
  auto p = PredictMotion(track, track.last().position + Vec2(0, 0.2), settings);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->distance_m, kSpeed * 1.0, 1e-6);
  EXPECT_NEAR((p->point - (track.last().position + Vec2(kSpeed, 0))).norm(), 0.0, 1e-6);
  // Far: half the distance to the last sighting.
  p = PredictMotion(track, track.last().position + Vec2(0, 4.0), settings);
  EXPECT_NEAR(p->distance_m, 2.0, 1e-9);
  EXPECT_EQ(p->pattern, MotionPattern::kLine);
}

TEST(PredictionTest, StationaryTargetIsPredictedWhereItStands) {
  SightingTrack track;
  for (int i = 0; i < 20; ++i) track.Add(i * 0.05, Vec2(2.0, 2.0));
  const auto p = PredictMotion(track, Vec2(0, 0), PredictionSettings{});
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->pattern, MotionPattern::kStationary);
  EXPECT_NEAR((p->point - Vec2(2, 2)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(PredictMotion(SightingTrack{}, Vec2(0, 0), PredictionSettings{}).has_value());
}

TEST(PredictionTest, OnlyTheRecentWindowCounts) {
  // A circle long ago, then a straight run over the last 2 s: the track is a line.
  std::mt19937_64 rng(3);
  SightingTrack track;
  const Path circle = CirclePath({2, 2}, 0.0, 30 * kIn, true);
  for (int i = 0; i <= 60; ++i) track.Add(i / kRate, circle(kSpeed * i / kRate));
  const Vec2 start = track.last().position;
  for (int i = 1; i <= 40; ++i) {
    track.Add(3.0 + i / kRate, start + Vec2(kSpeed * i / kRate, 0.0));
  }
  EXPECT_EQ(ClassifyTrack(track, PredictionSettings{}).pattern, MotionPattern::kLine);
}

TEST(PredictionTest, TrackIgnoresResentAndOldSightings) {
  SightingTrack track(1.0);
  track.Add(1.0, Vec2(0, 0));
  track.Add(1.0, Vec2(5, 5));  // same time: a resend
  track.Add(0.5, Vec2(5, 5));  // older
  EXPECT_EQ(track.size(), 1u);
  track.Add(3.0, Vec2(1, 0));  // drops the sighting older than keep_s
  EXPECT_EQ(track.size(), 1u);
  EXPECT_EQ(track.last().position, Vec2(1, 0));
}

TEST(PredictionTest, VelocitiesFollowTheTrack) {
  std::vector<Sighting> s = {{0.0, {0, 0}}, {0.5, {1, 0}}, {1.0, {2, 1}}};
  const auto v = EstimateVelocities(s);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_NEAR((v[0] - Vec2(2, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((v[1] - Vec2(2, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((v[2] - Vec2(2, 2)).norm(), 0.0, 1e-12);
}

TEST(PredictionTest, TaubinFitRecoversAShortArc) {
  // A 30-degree arc of radius 2 m: Kasa's fit would shrink it under noise; Taubin's does not.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.002);
  std::vector<Vec2> pts;
  for (int i = 0; i <= 30; ++i) {
    const double a = DegToRad(i);
    pts.emplace_back(1.0 + 2.0 * std::cos(a) + noise(rng), -1.0 + 2.0 * std::sin(a) + noise(rng));
  }
  const CircleFit fit = FitCircleTaubin(pts);
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.radius_m, 2.0, 0.05);
  EXPECT_NEAR((fit.centre - Vec2(1.0, -1.0)).norm(), 0.0, 0.05);
}

}  // namespace
}  // namespace pe::behaviour

namespace pe::behaviour {
namespace {

TEST(Intercept, HeadsForTheFirstPointThePursuerReachesNoLaterThanTheEvader) {
  MotionModel line;
  line.pattern = MotionPattern::kLine;
  line.last = Vec2::Zero();
  line.heading = Vec2::UnitX();
  line.speed_mps = 1.0;
  line.t_last_s = 10.0;
  // The evader runs along +x at 1 m/s towards a pursuer standing at (5, 0) at 1 m/s: they meet
  // half way.
  const Vec2 meet = InterceptPoint(line, {5.0, 0.0}, 1.0, 10.0);
  EXPECT_NEAR(meet.x(), 2.5, 0.05 + 1e-9);
  EXPECT_NEAR(meet.y(), 0.0, 1e-12);
  // Seen 1 s ago: the evader is taken to have gone on since.
  EXPECT_NEAR(InterceptPoint(line, {5.0, 0.0}, 1.0, 11.0).x(), 3.0, 0.05 + 1e-9);
  // A pursuer behind and no faster never catches up: the point at the horizon (5 s ahead).
  EXPECT_NEAR(InterceptPoint(line, {-3.0, 0.0}, 1.0, 10.0, 5.0).x(), 5.0, 1e-9);
}

}  // namespace
}  // namespace pe::behaviour
