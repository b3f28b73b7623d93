#pragma once
// Confidence intervals for the experiment's table: Wilson for win counts, bootstrap for means;
// the exact McNemar test for paired win counts and the median (pe_bench_chase).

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

// Exact two-sided McNemar test of paired binary outcomes: only_a pairs where only A succeeded,
// only_b where only B did. p = min(1, 2 P(X <= min(only_a, only_b))), X ~ Binomial(only_a +
// only_b, 1/2); 1 when there is no discordant pair.
double McNemarExactP(int only_a, int only_b);

// Median of the samples (the mean of the middle two for an even count); NaN when empty.
double Median(std::vector<double> samples);

}  // namespace pe::experiment
