#include "tools/pe_experiment/figures.hpp"

#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.hpp"
#include "tools/pe_experiment/report.hpp"

namespace pe::experiment {
namespace {

const cv::Scalar kBlue(200, 60, 0);
const cv::Scalar kRed(0, 0, 220);

cv::Point ToPixel(const OccupancyGrid& grid, const Vec2& p, double scale) {
  const double px = (p.x() - grid.origin().x()) / grid.resolution_m();
  const double py = grid.height() - (p.y() - grid.origin().y()) / grid.resolution_m();
  return {static_cast<int>(px * scale), static_cast<int>(py * scale)};
}

void DashedPath(cv::Mat& img, const OccupancyGrid& grid, const std::vector<TimedPoint>& path,
                double scale, const cv::Scalar& colour) {
  constexpr double kDash = 6.0, kGap = 4.0;  // [px]
  double phase = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const cv::Point2d a = ToPixel(grid, path[i - 1].p, scale);
    const cv::Point2d b = ToPixel(grid, path[i].p, scale);
    const double len = cv::norm(b - a);
    if (len <= 0) continue;
    double s = 0.0;
    while (s < len) {
      const bool on = phase < kDash;
      const double step = std::min(len - s, on ? kDash - phase : kDash + kGap - phase);
      if (on) {
        cv::line(img, a + (b - a) * (s / len), a + (b - a) * ((s + step) / len), colour, 1,
                 cv::LINE_AA);
      }
      s += step;
      phase += step;
      if (phase >= kDash + kGap) phase = 0.0;
    }
  }
}

void Cross(cv::Mat& img, cv::Point c, const cv::Scalar& colour) {
  constexpr int r = 5;
  cv::line(img, c + cv::Point(-r, -r), c + cv::Point(r, r), colour, 2, cv::LINE_AA);
  cv::line(img, c + cv::Point(-r, r), c + cv::Point(r, -r), colour, 2, cv::LINE_AA);
}

void Label(cv::Mat& img, const std::string& text, cv::Point at, const cv::Scalar& colour) {
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 3,
              cv::LINE_AA);
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, colour, 1, cv::LINE_AA);
}

void WritePng(const std::string& path, const cv::Mat& img) {
  if (!cv::imwrite(path, img)) throw InputError(path + ": cannot write the PNG");
}

}  // namespace

void DrawPathsFigure(const MapData& map, const Scenario& scenario,
                     const std::vector<EpisodeRecord>& records, const std::string& scenario_name,
                     const std::string& png_path) {
  constexpr double kScale = 1.5;
  cv::Mat img;
  cv::resize(map.picture_bgr, img, cv::Size(), kScale, kScale, cv::INTER_NEAREST);
  // Lighten the map so that the paths stand out.
  img = img * 0.5 + cv::Scalar(127, 127, 127);
  const OccupancyGrid& g = map.grid;
  int n = 0;
  for (const EpisodeRecord& r : records) {
    if (r.scenario != scenario_name || r.pursuer_path.empty()) continue;
    ++n;
    DashedPath(img, g, r.pursuer_path, kScale, kBlue);
    DashedPath(img, g, r.evader_path, kScale, kRed);
  }
  for (const EpisodeRecord& r : records) {
    if (r.scenario != scenario_name || r.pursuer_path.empty()) continue;
    Cross(img, ToPixel(g, r.pursuer_path.back().p, kScale), kBlue);
    Cross(img, ToPixel(g, r.evader_path.back().p, kScale), kRed);
  }
  const RobotSpec& pursuer = scenario.robots[scenario.pursuer_index()];
  const RobotSpec& evader = scenario.robots[scenario.first_evader_index()];
  const cv::Point ps = ToPixel(g, pursuer.start.position(), kScale);
  const cv::Point es = ToPixel(g, evader.start.position(), kScale);
  const cv::Point goal = ToPixel(g, scenario.goal.position, kScale);
  cv::circle(img, ps, 8, kBlue, 2, cv::LINE_AA);
  cv::circle(img, es, 8, kRed, 2, cv::LINE_AA);
  cv::circle(img, goal, static_cast<int>(scenario.goal.radius_m / g.resolution_m() * kScale),
             cv::Scalar(0, 150, 0), 2, cv::LINE_AA);
  Label(img, "Pursuer start", ps + cv::Point(10, -10), kBlue);
  Label(img, "Evader start", es + cv::Point(-110, -10), kRed);
  Label(img, "Goal", goal + cv::Point(12, 24), cv::Scalar(0, 120, 0));
  Label(img, scenario_name + ": " + std::to_string(n) + " episodes", cv::Point(10, 20),
        cv::Scalar(0, 0, 0));
  WritePng(png_path, img);
}

void DrawBehaviourFigure(const ExperimentConfig& config, const std::vector<EpisodeRecord>& records,
                         const std::string& png_path) {
  const auto pursuer_modes = ModeNames(records, true);
  const auto evader_modes = ModeNames(records, false);
  static const cv::Scalar kPalette[] = {{180, 119, 31},  {14, 127, 255},  {44, 160, 44},
                                        {40, 39, 214},   {189, 103, 148}, {75, 86, 140},
                                        {194, 119, 227}, {127, 127, 127}};
  const int bar_w = 500, bar_h = 26, left = 170, top = 50;
  const int rows = static_cast<int>(config.scenarios.size()) * 2;
  const int legend_rows = static_cast<int>(std::max(pursuer_modes.size(), evader_modes.size()));
  cv::Mat img(top + rows * (bar_h + 12) + 40 + legend_rows * 22 + 20, left + bar_w + 40, CV_8UC3,
              cv::Scalar(255, 255, 255));
  cv::putText(img, "Share of time in each behaviour", cv::Point(10, 25), cv::FONT_HERSHEY_SIMPLEX,
              0.7, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  int y = top;
  for (const ScenarioEntry& s : config.scenarios) {
    for (const bool pursuer : {true, false}) {
      std::map<std::string, double> total;
      double sum = 0.0;
      for (const EpisodeRecord& r : records) {
        if (r.scenario != s.name) continue;
        for (const auto& [m, t] : (pursuer ? r.pursuer : r.evader).mode_time_s) {
          total[m] += t;
          sum += t;
        }
      }
      cv::putText(img, s.name + (pursuer ? " pursuer" : " evader"), cv::Point(10, y + 18),
                  cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
      const auto& modes = pursuer ? pursuer_modes : evader_modes;
      double x = left;
      for (std::size_t k = 0; k < modes.size() && sum > 0; ++k) {
        const double w = bar_w * total[modes[k]] / sum;
        cv::rectangle(img, cv::Point(static_cast<int>(x), y),
                      cv::Point(static_cast<int>(x + w), y + bar_h), kPalette[k % 8], cv::FILLED);
        if (w > 34) {
          cv::putText(img,
                      std::to_string(static_cast<int>(100 * total[modes[k]] / sum + 0.5)) + "%",
                      cv::Point(static_cast<int>(x) + 3, y + 18), cv::FONT_HERSHEY_SIMPLEX, 0.42,
                      cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
        }
        x += w;
      }
      cv::rectangle(img, cv::Point(left, y), cv::Point(left + bar_w, y + bar_h),
                    cv::Scalar(0, 0, 0), 1);
      y += bar_h + 12;
    }
  }
  y += 20;
  for (int col = 0; col < 2; ++col) {
    const auto& modes = col == 0 ? pursuer_modes : evader_modes;
    for (std::size_t k = 0; k < modes.size(); ++k) {
      const int lx = 10 + col * 330, ly = y + static_cast<int>(k) * 22;
      cv::rectangle(img, cv::Point(lx, ly), cv::Point(lx + 14, ly + 14), kPalette[k % 8],
                    cv::FILLED);
      cv::putText(img, (col == 0 ? "pursuer: " : "evader: ") + modes[k],
                  cv::Point(lx + 20, ly + 12), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0),
                  1, cv::LINE_AA);
    }
  }
  WritePng(png_path, img);
}

}  // namespace pe::experiment
