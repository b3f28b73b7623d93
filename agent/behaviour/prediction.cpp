#include "agent/behaviour/prediction.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace pe::behaviour {

void SightingTrack::Add(double t_s, const Vec2& position) {
  if (!points_.empty() && t_s <= points_.back().t_s) return;
  points_.push_back({t_s, position});
  while (!points_.empty() && points_.front().t_s < t_s - keep_s_) points_.pop_front();
}

std::vector<Sighting> SightingTrack::Window(double t_end_s, double window_s) const {
  std::vector<Sighting> out;
  for (const Sighting& s : points_) {
    if (s.t_s >= t_end_s - window_s && s.t_s <= t_end_s) out.push_back(s);
  }
  return out;
}

std::vector<Vec2> EstimateVelocities(const std::vector<Sighting>& track) {
  std::vector<Vec2> v(track.size(), Vec2::Zero());
  if (track.size() < 2) return v;
  for (std::size_t i = 0; i < track.size(); ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 == track.size() ? i : i + 1;
    const double dt = track[b].t_s - track[a].t_s;
    if (dt > 0.0) v[i] = (track[b].position - track[a].position) / dt;
  }
  return v;
}

std::string_view PatternName(MotionPattern pattern) {
  switch (pattern) {
    case MotionPattern::kUnknown:
      return "unknown";
    case MotionPattern::kStationary:
      return "stationary";
    case MotionPattern::kLine:
      return "line";
    case MotionPattern::kTurnLeft:
      return "turn_left";
    case MotionPattern::kTurnRight:
      return "turn_right";
    case MotionPattern::kCircleLeft:
      return "circle_left";
    case MotionPattern::kCircleRight:
      return "circle_right";
  }
  return "unknown";
}

namespace {

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

LineFit FitLineRange(const std::vector<Vec2>& pts, std::size_t begin, std::size_t end) {
  LineFit fit;
  const double n = static_cast<double>(end - begin);
  Vec2 mean = Vec2::Zero();
  for (std::size_t i = begin; i < end; ++i) mean += pts[i];
  mean /= n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    const Vec2 d = pts[i] - mean;
    sxx += d.x() * d.x();
    sxy += d.x() * d.y();
    syy += d.y() * d.y();
  }
  // Principal axis of the scatter matrix; the smaller eigenvalue is the orthogonal RSS.
  const double tr = sxx + syy;
  const double det = sxx * syy - sxy * sxy;
  const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  const double big = 0.5 * tr + disc;
  fit.rss = std::max(0.0, 0.5 * tr - disc);
  Vec2 dir =
      std::abs(sxy) > 1e-18 ? Vec2(big - syy, sxy) : (sxx >= syy ? Vec2(1.0, 0.0) : Vec2(0.0, 1.0));
  dir.normalize();
  if (dir.dot(pts[end - 1] - pts[begin]) < 0.0) dir = -dir;
  fit.point = mean;
  fit.dir = dir;
  return fit;
}

Vec2 Project(const LineFit& line, const Vec2& p) {
  return line.point + line.dir * line.dir.dot(p - line.point);
}

struct TurnFit {
  LineFit leg1, leg2;
  std::size_t split = 0;
  double rss = std::numeric_limits<double>::infinity();
};

TurnFit FitTurn(const std::vector<Vec2>& pts, int min_leg_points) {
  TurnFit best;
  const std::size_t n = pts.size();
  const std::size_t m = static_cast<std::size_t>(min_leg_points);
  if (n < 2 * m - 1) return best;
  for (std::size_t k = m - 1; k + m <= n; ++k) {
    const LineFit a = FitLineRange(pts, 0, k + 1);
    const LineFit b = FitLineRange(pts, k, n);
    if (a.rss + b.rss < best.rss) best = {a, b, k, a.rss + b.rss};
  }
  return best;
}

double SweptAngle(const std::vector<Vec2>& pts, const Vec2& centre) {
  double total = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Vec2 a = pts[i - 1] - centre;
    const Vec2 b = pts[i] - centre;
    total += std::atan2(Cross(a, b), a.dot(b));
  }
  return total;
}

}  // namespace

LineFit FitLine(const std::vector<Vec2>& pts) {
  assert(pts.size() >= 2);
  return FitLineRange(pts, 0, pts.size());
}

CircleFit FitCircleTaubin(const std::vector<Vec2>& pts) {
  CircleFit fit;
  const std::size_t count = pts.size();
  if (count < 3) return fit;
  const double n = static_cast<double>(count);
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : pts) mean += p;
  mean /= n;
  double mxx = 0, myy = 0, mxy = 0, mxz = 0, myz = 0, mzz = 0;
  for (const Vec2& p : pts) {
    const double xi = p.x() - mean.x();
    const double yi = p.y() - mean.y();
    const double zi = xi * xi + yi * yi;
    mxy += xi * yi;
    mxx += xi * xi;
    myy += yi * yi;
    mxz += xi * zi;
    myz += yi * zi;
    mzz += zi * zi;
  }
  mxx /= n;
  myy /= n;
  mxy /= n;
  mxz /= n;
  myz /= n;
  mzz /= n;
  const double mz = mxx + myy;
  const double cov_xy = mxx * myy - mxy * mxy;
  const double var_z = mzz - mz * mz;
  const double a3 = 4.0 * mz;
  const double a2 = -3.0 * mz * mz - mzz;
  const double a1 = var_z * mz + 4.0 * cov_xy * mz - mxz * mxz - myz * myz;
  const double a0 = mxz * (mxz * myy - myz * mxy) + myz * (myz * mxx - mxz * mxy) - var_z * cov_xy;
  const double a22 = a2 + a2;
  const double a33 = a3 + a3 + a3;
  // Newton's method on the characteristic polynomial, from x = 0 (Chernov).
  double x = 0.0;
  double y = a0;
  for (int iter = 0; iter < 99; ++iter) {
    const double dy = a1 + x * (a22 + a33 * x);
    const double x_new = x - y / dy;
    if (x_new == x || !std::isfinite(x_new)) break;
    const double y_new = a0 + x_new * (a1 + x_new * (a2 + x_new * a3));
    if (std::abs(y_new) >= std::abs(y)) break;
    x = x_new;
    y = y_new;
  }
  const double det = x * x - x * mz + cov_xy;
  if (std::abs(det) < 1e-300) return fit;
  const double cx = (mxz * (myy - x) - myz * mxy) / det / 2.0;
  const double cy = (myz * (mxx - x) - mxz * mxy) / det / 2.0;
  fit.centre = Vec2(cx, cy) + mean;
  fit.radius_m = std::sqrt(cx * cx + cy * cy + mz);
  if (!std::isfinite(fit.radius_m) || !fit.centre.allFinite()) return fit;
  for (const Vec2& p : pts) {
    const double r = (p - fit.centre).norm() - fit.radius_m;
    fit.rss += r * r;
  }
  fit.ok = true;
  return fit;
}

Vec2 MotionModel::PointAhead(double d_m) const {
  switch (pattern) {
    case MotionPattern::kUnknown:
    case MotionPattern::kStationary:
      return last;
    case MotionPattern::kLine:
    case MotionPattern::kTurnLeft:
    case MotionPattern::kTurnRight:
      return last + heading * d_m;
    case MotionPattern::kCircleLeft:
    case MotionPattern::kCircleRight: {
      const double sign = pattern == MotionPattern::kCircleLeft ? 1.0 : -1.0;
      const double a = sign * d_m / radius_m;
      const Vec2 r = last - centre;
      return centre + Vec2(std::cos(a) * r.x() - std::sin(a) * r.y(),
                           std::sin(a) * r.x() + std::cos(a) * r.y());
    }
  }
  return last;
}

MotionModel ClassifyTrack(const SightingTrack& track, const PredictionSettings& settings) {
  MotionModel model;
  if (track.empty()) return model;
  const std::vector<Sighting> window = track.Window(track.last().t_s, settings.window_s);
  std::vector<Vec2> pts;
  pts.reserve(window.size());
  for (const Sighting& s : window) pts.push_back(s.position);
  model.t_last_s = window.back().t_s;
  model.last = pts.back();
  model.pattern = MotionPattern::kStationary;
  double moved = 0.0;
  for (const Vec2& p : pts) moved = std::max(moved, (p - pts.back()).norm());
  if (pts.size() < 2 || moved < settings.stationary_m) return model;
  const double dt = window.back().t_s - window.front().t_s;
  const double n = static_cast<double>(pts.size());
  const double floor_rss = n * settings.noise_floor_m * settings.noise_floor_m;
  const auto bic = [&](double rss, double k) {
    return n * std::log(std::max(rss, floor_rss) / n) + k * std::log(n);
  };

  const LineFit line = FitLine(pts);
  double best_bic = bic(line.rss, 2.0);
  enum class Best { kLine, kCircle, kTurn } best = Best::kLine;

  const CircleFit circle = FitCircleTaubin(pts);
  double swept = 0.0;
  if (circle.ok && circle.radius_m <= settings.max_radius_m) {
    swept = SweptAngle(pts, circle.centre);
    const double b = bic(circle.rss, 3.0);
    if (std::abs(swept) >= DegToRad(settings.min_arc_deg) && b < best_bic) {
      best_bic = b;
      best = Best::kCircle;
    }
  }
  const TurnFit turn = FitTurn(pts, settings.min_leg_points);
  double turn_rad = 0.0;
  if (std::isfinite(turn.rss)) {
    turn_rad = std::atan2(Cross(turn.leg1.dir, turn.leg2.dir), turn.leg1.dir.dot(turn.leg2.dir));
    const double b = bic(turn.rss, 5.0);
    if (std::abs(turn_rad) >= DegToRad(settings.min_turn_deg) && b < best_bic) {
      best_bic = b;
      best = Best::kTurn;
    }
  }

  switch (best) {
    case Best::kLine: {
      model.pattern = MotionPattern::kLine;
      model.last = Project(line, pts.back());
      model.heading = line.dir;
      const double len = line.dir.dot(pts.back() - pts.front());
      model.speed_mps = dt > 0.0 ? std::max(0.0, len) / dt : 0.0;
      break;
    }
    case Best::kCircle: {
      const bool left = swept > 0.0;
      model.pattern = left ? MotionPattern::kCircleLeft : MotionPattern::kCircleRight;
      model.centre = circle.centre;
      model.radius_m = circle.radius_m;
      const Vec2 r = (pts.back() - circle.centre).normalized();
      model.last = circle.centre + circle.radius_m * r;
      model.heading = left ? Vec2(-r.y(), r.x()) : Vec2(r.y(), -r.x());
      model.speed_mps = dt > 0.0 ? circle.radius_m * std::abs(swept) / dt : 0.0;
      break;
    }
    case Best::kTurn: {
      model.pattern = turn_rad > 0.0 ? MotionPattern::kTurnLeft : MotionPattern::kTurnRight;
      model.turn_rad = turn_rad;
      // Corner: where the two legs' lines meet.
      const Vec2 d1 = turn.leg1.dir;
      const Vec2 d2 = turn.leg2.dir;
      const double s = Cross(turn.leg2.point - turn.leg1.point, d2) / Cross(d1, d2);
      model.corner = turn.leg1.point + s * d1;
      model.last = Project(turn.leg2, pts.back());
      model.heading = d2;
      const double len = std::max(0.0, d1.dot(model.corner - pts.front())) +
                         std::max(0.0, d2.dot(model.last - model.corner));
      model.speed_mps = dt > 0.0 ? len / dt : 0.0;
      break;
    }
  }
  return model;
}

double PredictionDistance(double d_evader_m, double speed_mps, double min_time_s) {
  return std::max(0.5 * d_evader_m, speed_mps * min_time_s);
}

Vec2 InterceptPoint(const MotionModel& model, const Vec2& pursuer, double pursuer_speed_mps,
                    double now_s, double horizon_s) {
  constexpr double kStepS = 0.05;
  const double since_s = std::max(0.0, now_s - model.t_last_s);
  Vec2 e = model.PointAhead(model.speed_mps * since_s);
  for (double t = 0.0; t <= horizon_s + 1e-9; t += kStepS) {
    e = model.PointAhead(model.speed_mps * (since_s + t));
    if ((e - pursuer).norm() <= pursuer_speed_mps * t) return e;
  }
  return e;
}

std::optional<Prediction> PredictMotion(const SightingTrack& track, const Vec2& observer,
                                        const PredictionSettings& settings) {
  if (track.empty()) return std::nullopt;
  const MotionModel model = ClassifyTrack(track, settings);
  Prediction p;
  p.pattern = model.pattern;
  if (model.pattern == MotionPattern::kStationary) {
    p.point = model.last;
    return p;
  }
  const double d_evader = (observer - track.last().position).norm();
  p.speed_mps = model.speed_mps;
  p.distance_m = PredictionDistance(d_evader, model.speed_mps, settings.min_time_s);
  p.point = model.PointAhead(p.distance_m);
  return p;
}

}  // namespace pe::behaviour
