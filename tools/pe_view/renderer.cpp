#include "tools/pe_view/renderer.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>

#include "common/belief_code.hpp"

namespace pe::view {
namespace {

const cv::Scalar kGoalBgr(0, 170, 0);
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kWhite(255, 255, 255);

bool IsPursuer(const std::string& role) { return role == "pursuer"; }

cv::Scalar RoleColour(const std::string& role) {
  return IsPursuer(role) ? kPursuerBgr : kEvaderBgr;
}
// Lighter and darker shades of a role's colour, for rays and trails.
cv::Scalar Mix(const cv::Scalar& c, const cv::Scalar& with, double w) {
  return c * (1.0 - w) + with * w;
}

// The pixel that holds a sub-pixel point (pixel i spans [i, i + 1)).
cv::Point Pt(const cv::Point2d& p) {
  return {static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))};
}

void Label(cv::Mat& img, const std::string& text, cv::Point at, double size = 0.45) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, size, 1, &base);
  cv::rectangle(img, at + cv::Point(-2, base), at + cv::Point(sz.width + 2, -sz.height - 2), kWhite,
                cv::FILLED);
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, size, kBlack, 1, cv::LINE_AA);
}

const pe::robot_state_t* FindRobot(const pe::world_state_t* truth, const std::string& id) {
  if (truth == nullptr) return nullptr;
  for (const pe::robot_state_t& r : truth->robots) {
    if (r.robot_id == id) return &r;
  }
  return nullptr;
}

template <typename Map>
const typename Map::mapped_type::value_type* LastOf(const Map& m, const std::string& id,
                                                    std::int64_t t_us) {
  const auto it = m.find(id);
  return it == m.end() ? nullptr : logs::LastAtOrBefore(it->second, t_us);
}

}  // namespace

Renderer::Renderer(const MapData& map, const Scenario* scenario, const RenderOptions& options)
    : map_(map), scenario_(scenario), options_(options) {
  const double s = options.scale;
  const int w = static_cast<int>(std::lround(map.grid.width() * s));
  const int h = static_cast<int>(std::lround(map.grid.height() * s));
  layout_.scale = s;
  layout_.world = cv::Rect(0, kBarPx, w, h);
  layout_.pursuer_pane = cv::Rect(w, kBarPx, w / 2, h / 2);
  layout_.evader_pane = cv::Rect(w, kBarPx + h / 2, w / 2, h / 2);
  layout_.canvas = cv::Size(w + w / 2, kBarPx + h);
  cv::resize(map.picture_bgr, world_bg_, cv::Size(w, h), 0, 0,
             s >= 1.0 ? cv::INTER_NEAREST : cv::INTER_AREA);
}

cv::Point2d Renderer::ToPane(const Vec2& p, const cv::Rect& pane) const {
  const OccupancyGrid& g = map_.grid;
  const double u = (p.x() - g.origin().x()) / g.width_m();   // 0..1 left to right
  const double v = (p.y() - g.origin().y()) / g.height_m();  // 0..1 bottom to top
  return {pane.x + u * pane.width, pane.y + (1.0 - v) * pane.height};
}

cv::Mat Renderer::Render(const logs::EpisodeLog& log, std::int64_t t_us) const {
  cv::Mat canvas(layout_.canvas, CV_8UC3, kWhite);
  DrawWorld(log, t_us, canvas);
  // One pane per role: the first pursuer's and the first evader's belief.
  const pe::world_state_t* truth = logs::LastAtOrBefore(log.truth(), t_us);
  std::string pursuer_id, evader_id;
  if (truth != nullptr) {
    for (const pe::robot_state_t& r : truth->robots) {
      std::string& id = IsPursuer(r.role) ? pursuer_id : evader_id;
      if (id.empty()) id = r.robot_id;
    }
  } else if (scenario_ != nullptr) {
    pursuer_id = scenario_->robots[static_cast<std::size_t>(scenario_->pursuer_index())].id;
    evader_id = scenario_->robots[static_cast<std::size_t>(scenario_->first_evader_index())].id;
  }
  DrawBelief(log, pursuer_id, true, t_us, layout_.pursuer_pane, canvas);
  DrawBelief(log, evader_id, false, t_us, layout_.evader_pane, canvas);
  cv::line(canvas, {layout_.world.width, kBarPx}, {layout_.world.width, canvas.rows}, kBlack, 1);
  cv::putText(canvas, StatusText(log, t_us), {6, kBarPx - 9}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kBlack,
              1, cv::LINE_AA);
  return canvas;
}

void Renderer::DrawWorld(const logs::EpisodeLog& log, std::int64_t t_us, cv::Mat& canvas) const {
  cv::Mat world = canvas(layout_.world);
  world_bg_.copyTo(world);
  const cv::Point offset(-layout_.world.x, -layout_.world.y);
  const auto px = [&](double x, double y) { return Pt(WorldToPixel(Vec2(x, y))) + offset; };
  const double s = layout_.scale;
  const pe::world_state_t* truth = logs::LastAtOrBefore(log.truth(), t_us);

  if (scenario_ != nullptr) {
    const Vec2& g = scenario_->goal.position;
    const int r = std::max(
        2, static_cast<int>(std::lround(scenario_->goal.radius_m / map_.grid.resolution_m() * s)));
    cv::circle(world, px(g.x(), g.y()), r, kGoalBgr, 2, cv::LINE_AA);
    cv::drawMarker(world, px(g.x(), g.y()), kGoalBgr, cv::MARKER_CROSS, r, 1);
  }
  if (truth == nullptr) return;

  if (options_.rays) {
    cv::Mat rays = world.clone();
    for (const pe::robot_state_t& r : truth->robots) {
      const pe::sensor_frame_t* f = LastOf(log.sensors(), r.robot_id, t_us);
      if (f == nullptr) continue;
      const cv::Scalar c = Mix(RoleColour(r.role), kWhite, 0.55);
      for (std::size_t i = 0; i < f->ray_angle.size() && i < f->ray_distance.size(); ++i) {
        const double a = f->theta + f->ray_angle[i];
        const double d = f->ray_distance[i];
        cv::line(rays, px(f->x, f->y), px(f->x + d * std::cos(a), f->y + d * std::sin(a)), c, 1,
                 cv::LINE_AA);
      }
    }
    cv::addWeighted(rays, 0.6, world, 0.4, 0.0, world);
  }

  if (options_.trails) {
    for (std::size_t k = 0; k < truth->robots.size(); ++k) {
      std::vector<cv::Point> trail;
      for (const pe::world_state_t& t : log.truth()) {
        if (t.utime > t_us) break;
        if (k < t.robots.size()) trail.push_back(px(t.robots[k].x, t.robots[k].y));
      }
      cv::polylines(world, trail, false, Mix(RoleColour(truth->robots[k].role), kBlack, 0.35), 1,
                    cv::LINE_AA);
    }
  }

  for (const pe::robot_state_t& r : truth->robots) {
    const pe::agent_telemetry_t* tel = LastOf(log.telemetry(), r.robot_id, t_us);
    const cv::Scalar c = RoleColour(r.role);
    if (options_.paths && tel != nullptr) {
      std::vector<cv::Point> path;
      for (std::size_t i = 0; i < tel->path_x.size() && i < tel->path_y.size(); ++i) {
        path.push_back(px(tel->path_x[i], tel->path_y[i]));
      }
      cv::polylines(world, path, false, Mix(c, kWhite, 0.3), 2, cv::LINE_AA);
      if (tel->has_goal) {
        cv::drawMarker(world, px(tel->goal_x, tel->goal_y), c, cv::MARKER_TILTED_CROSS, 12, 2);
      }
      if (tel->has_prediction) {
        cv::drawMarker(world, px(tel->prediction_x, tel->prediction_y), c, cv::MARKER_DIAMOND, 12,
                       2);
      }
    }
  }

  for (const pe::robot_state_t& r : truth->robots) {
    TriangleShape shape;
    if (scenario_ != nullptr) {
      for (const RobotSpec& spec : scenario_->robots) {
        if (spec.id == r.robot_id) shape = spec.shape;
      }
    }
    const Triangle tri = TriangleVertices(Pose2{r.x, r.y, r.theta}, shape);
    std::vector<cv::Point> poly;
    for (const Vec2& v : tri) poly.push_back(px(v.x(), v.y()));
    cv::fillConvexPoly(world, poly, RoleColour(r.role), cv::LINE_AA);
    cv::polylines(world, poly, true, kBlack, 1, cv::LINE_AA);
    const pe::agent_telemetry_t* tel = LastOf(log.telemetry(), r.robot_id, t_us);
    const std::string text = r.robot_id + (tel != nullptr ? " " + tel->mode : "");
    const cv::Point at = px(r.x, r.y) + cv::Point(14, -14);
    Label(
        world, text,
        {std::clamp(at.x, 2, std::max(2, world.cols - 120)), std::clamp(at.y, 14, world.rows - 4)});
  }
}

void Renderer::DrawBelief(const logs::EpisodeLog& log, const std::string& robot_id, bool pursuer,
                          std::int64_t t_us, const cv::Rect& pane, cv::Mat& canvas) const {
  cv::Mat img = canvas(pane);
  img.setTo(cv::Scalar::all(kUnknownGrey));
  const cv::Point offset(-pane.x, -pane.y);
  const auto px = [&](double x, double y) { return Pt(ToPane(Vec2(x, y), pane)) + offset; };
  const pe::belief_map_t* b = LastOf(log.beliefs(), robot_id, t_us);
  if (b != nullptr) {
    if (const std::optional<OccupancyGrid> belief = DecodeBelief(*b)) {
      const OccupancyGrid& grid = *belief;
      // Several cells per pane pixel: occupied wins over free, free over unknown, so that
      // one-cell walls survive the reduction.
      cv::Mat rank(img.size(), CV_8U, cv::Scalar(0));
      for (int iy = 0; iy < grid.height(); ++iy) {
        for (int ix = 0; ix < grid.width(); ++ix) {
          const Cell c = grid.At(ix, iy);
          if (c == Cell::kUnknown) continue;
          const cv::Point p = px(grid.CellCenter(ix, iy).x(), grid.CellCenter(ix, iy).y());
          if (p.x < 0 || p.y < 0 || p.x >= img.cols || p.y >= img.rows) continue;
          std::uint8_t& r = rank.at<std::uint8_t>(p);
          const std::uint8_t want = c == Cell::kOccupied ? 2 : 1;
          if (want > r) r = want;
        }
      }
      img.setTo(kWhite, rank == 1);
      img.setTo(kBlack, rank == 2);
    }
  }
  const pe::world_state_t* truth = logs::LastAtOrBefore(log.truth(), t_us);
  const pe::robot_state_t* self = FindRobot(truth, robot_id);
  const cv::Scalar c = pursuer ? kPursuerBgr : kEvaderBgr;
  if (const pe::agent_telemetry_t* tel = LastOf(log.telemetry(), robot_id, t_us)) {
    std::vector<cv::Point> path;
    for (std::size_t i = 0; i < tel->path_x.size() && i < tel->path_y.size(); ++i) {
      path.push_back(px(tel->path_x[i], tel->path_y[i]));
    }
    cv::polylines(img, path, false, c, 1, cv::LINE_AA);
  }
  if (self != nullptr) {
    TriangleShape shape;
    const Triangle tri = TriangleVertices(Pose2{self->x, self->y, self->theta}, shape);
    std::vector<cv::Point> poly;
    for (const Vec2& v : tri) poly.push_back(px(v.x(), v.y()));
    cv::fillConvexPoly(img, poly, c, cv::LINE_AA);
  }
  cv::rectangle(img, cv::Rect(0, 0, img.cols, img.rows), kBlack, 1);
  Label(img, pursuer ? "Pursuer view" : "Evader view", {6, 18});
}

std::string StatusText(const logs::EpisodeLog& log, std::int64_t t_us) {
  const pe::world_state_t* truth = logs::LastAtOrBefore(log.truth(), t_us);
  char buf[64];
  std::snprintf(buf, sizeof buf, "t = %.2f s", (truth != nullptr ? truth->utime : 0) * 1e-6);
  std::string text = buf;
  if (truth != nullptr) {
    for (const pe::robot_state_t& r : truth->robots) {
      const pe::agent_telemetry_t* tel = LastOf(log.telemetry(), r.robot_id, t_us);
      text += "   " + r.robot_id + " " + r.role + ": " + (tel != nullptr ? tel->mode : "?");
    }
  }
  if (const pe::episode_status_t* e = logs::LastAtOrBefore(log.episodes(), t_us);
      e != nullptr && e->state != pe::episode_status_t::RUNNING) {
    text += "   [" + e->outcome + "]";
  }
  return text;
}

}  // namespace pe::view
