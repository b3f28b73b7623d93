#pragma once
// Sensing: turns the vision rays that hit another robot into a time-stamped Sighting (one per
// robot per frame) and keeps the history. The position estimate is the mean of the hit points,
// each pushed on along its ray by the other robot's inradius (the rays stop at its boundary).

#include <cstddef>

#include "agent/hal/sensor_frame.hpp"
#include "agent/state.hpp"
#include "agent/task.hpp"
#include "common/geometry.hpp"

namespace pe::agent {

// Inradius of the isosceles triangle: area / semi-perimeter.
double Inradius(const TriangleShape& shape);

// Sightings in one frame, one per robot hit (in order of robot index).
std::vector<Sighting> ExtractSightings(const SensorFrame& frame, double push_m);

class SensingTask : public Task {
 public:
  // `other_footprint`: the shape assumed for robots seen; `max_history`: oldest sightings drop.
  SensingTask(const TriangleShape& other_footprint, std::size_t max_history = 20000);
  std::string Name() const override { return "sensing"; }
  void Run(AgentState& state) override;

 private:
  double push_m_;
  std::size_t max_history_;
};

}  // namespace pe::agent
