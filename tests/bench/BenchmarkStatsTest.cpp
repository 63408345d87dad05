// The benchmark programs' statistics (benchmarks/BenchmarkStats.h): the bootstrap interval that says whether a
// verdict on medians is resolved by the runs measured.

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "../benchmarks/BenchmarkStats.h"

using bgonav::benchmark::bootstrapMedianRatio;
using bgonav::benchmark::Interval;
using bgonav::benchmark::medianRatio;

namespace
{
    constexpr double kInf = std::numeric_limits<double>::infinity();

    std::vector<double> evenlySpread(double lo, double hi, int n)
    {
        std::vector<double> v;
        for (int i = 0; i < n; ++i)
            v.push_back(lo + (hi - lo) * i / (n - 1));
        return v;
    }
}  // namespace

TEST(BenchmarkStats, MedianRatioOfMissesFollowsTheVerdictRule)
{
    EXPECT_EQ(medianRatio(3., 1.5), 2.);
    EXPECT_EQ(medianRatio(kInf, kInf), 1.);  // neither leads
    EXPECT_EQ(medianRatio(kInf, 2.), kInf);
    EXPECT_EQ(medianRatio(2., kInf), 0.);
}

TEST(BenchmarkStats, BootstrapIntervalHoldsTheRatioAndIsRepeatable)
{
    const std::vector<double> slow = evenlySpread(1.5, 3.5, 100), fast = evenlySpread(1., 3., 100);
    const Interval a = bootstrapMedianRatio(slow, fast, 2000, 0.95, 7);
    const Interval b = bootstrapMedianRatio(slow, fast, 2000, 0.95, 7);
    EXPECT_EQ(a.lo, b.lo);
    EXPECT_EQ(a.hi, b.hi);
    const double point = 2.5 / 2.;
    EXPECT_LT(a.lo, point);
    EXPECT_GT(a.hi, point);
    // Overlapping samples 25 % apart in the median: 100 runs resolve the order...
    EXPECT_GT(a.lo, 1.);
    // ...and a wider interval for fewer runs.
    const Interval few = bootstrapMedianRatio(evenlySpread(1.5, 3.5, 10), evenlySpread(1., 3., 10), 2000, 0.95, 7);
    EXPECT_GT(few.hi - few.lo, a.hi - a.lo);
    EXPECT_LT(few.lo, 1.);
}

TEST(BenchmarkStats, BootstrapOfConstantsIsThePointAndOfMissesIsInfinite)
{
    const Interval constant = bootstrapMedianRatio(std::vector<double>(50, 2.), std::vector<double>(40, 1.), 500, 0.95, 1);
    EXPECT_EQ(constant.lo, 2.);
    EXPECT_EQ(constant.hi, 2.);
    // A row that reaches 5 % in 30 of 100 runs has an infinite median in (nearly) every resample.
    std::vector<double> rare(70, kInf);
    for (int i = 0; i < 30; ++i)
        rare.push_back(1.);
    const Interval misses = bootstrapMedianRatio(rare, evenlySpread(1., 2., 100), 2000, 0.95, 3);
    EXPECT_EQ(misses.lo, kInf);
    EXPECT_EQ(misses.hi, kInf);
    const Interval none = bootstrapMedianRatio(std::vector<double>(20, kInf), std::vector<double>(20, kInf), 100, 0.95, 3);
    EXPECT_EQ(none.lo, 1.);
    EXPECT_EQ(none.hi, 1.);
    EXPECT_TRUE(std::isnan(bootstrapMedianRatio({}, {1.}, 100, 0.95, 1).lo));
}
