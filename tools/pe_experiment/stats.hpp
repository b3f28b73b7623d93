#pragma once
// Confidence intervals for the experiment's table: Wilson for win counts, bootstrap for means.

#include <vector>

namespace pe::experiment {

struct Interval {
  double value = 0.0;  // the estimate (a proportion or a mean)
  double low = 0.0;
  double high = 0.0;
  int n = 0;
};

// 95 % Wilson score interval of a proportion `successes / n` (n = 0 gives [0, 1]).
Interval WilsonInterval(int successes, int n);

// Mean and 95 % percentile-bootstrap interval of the samples (deterministic; one sample: the
// interval is the point).
Interval MeanInterval(const std::vector<double>& samples);

}  // namespace pe::experiment
