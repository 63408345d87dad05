// bgonav::EuclideanNearestNeighbors against a brute-force search written here, below its GNAT threshold (the
// contiguous scan) and past it (the GNAT), and its bookkeeping (remove, list, clear).

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/util/Exception.h>

#include "bgonav/ompl_plugins/EuclideanNearestNeighbors.h"

namespace
{
    using Point = std::vector<double>;
    using Structure = bgonav::EuclideanNearestNeighbors<const Point *>;

    double euclidean(const Point *a, const Point *b)
    {
        double sum = 0.;
        for (std::size_t i = 0; i < a->size(); ++i)
            sum += ((*a)[i] - (*b)[i]) * ((*a)[i] - (*b)[i]);
        return std::sqrt(sum);
    }

    std::vector<Point> randomPoints(std::size_t n, unsigned int dim, std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> uniform(-50., 50.);
        std::vector<Point> points(n, Point(dim));
        for (Point &p : points)
            for (double &c : p)
                c = uniform(rng);
        return points;
    }

    /** Every element sorted by distance to q (ties by index, which random points do not have). */
    std::vector<const Point *> byDistance(const std::vector<const Point *> &elements, const Point &q)
    {
        std::vector<const Point *> sorted = elements;
        std::stable_sort(sorted.begin(), sorted.end(),
                         [&](const Point *a, const Point *b) { return euclidean(a, &q) < euclidean(b, &q); });
        return sorted;
    }

    Structure makeStructure(unsigned int dim, std::size_t threshold)
    {
        Structure nn(dim, [](const Point *const &p) { return p->data(); }, threshold);
        nn.setDistanceFunction(euclidean);
        return nn;
    }
}  // namespace

class EveryDimensionAndThreshold : public ::testing::TestWithParam<std::tuple<unsigned int, std::size_t>>
{
};

TEST_P(EveryDimensionAndThreshold, AnswersAsABruteForceSearchDoes)
{
    const auto [dim, threshold] = GetParam();
    std::mt19937 rng(7 + dim);
    const std::vector<Point> points = randomPoints(300, dim, rng);
    const std::vector<Point> queries = randomPoints(60, dim, rng);
    Structure nn = makeStructure(dim, threshold);
    std::vector<const Point *> added;
    for (const Point &p : points)
    {
        nn.add(&p);
        added.push_back(&p);
        // Queries at several sizes, so that the scan and (past the threshold) the GNAT both answer.
        if (added.size() % 37 != 1)
            continue;
        for (const Point &q : queries)
        {
            const std::vector<const Point *> expected = byDistance(added, q);
            ASSERT_EQ(nn.nearest(&q), expected.front());
            std::vector<const Point *> k;
            nn.nearestK(&q, 7, k);
            ASSERT_EQ(k, std::vector<const Point *>(expected.begin(),
                                                    expected.begin() + std::min<std::size_t>(7, expected.size())));
            const double radius = 25.;
            std::vector<const Point *> r, within;
            nn.nearestR(&q, radius, r);
            for (const Point *e : expected)
                if (euclidean(e, &q) <= radius)
                    within.push_back(e);
            ASSERT_EQ(r, within);
        }
    }
    EXPECT_EQ(nn.size(), points.size());
    EXPECT_EQ(nn.usesGnat(), points.size() > threshold);
    std::vector<const Point *> listed;
    nn.list(listed);
    std::sort(listed.begin(), listed.end());
    std::sort(added.begin(), added.end());
    EXPECT_EQ(listed, added);
}

INSTANTIATE_TEST_SUITE_P(EuclideanNearestNeighbors, EveryDimensionAndThreshold,
                         ::testing::Combine(::testing::Values(2u, 3u, 5u),
                                            ::testing::Values(std::size_t(16), Structure::kDefaultGnatThreshold,
                                                              std::numeric_limits<std::size_t>::max())));

TEST(EuclideanNearestNeighbors, RemoveTakesOneElementOutBeforeAndAfterTheHandOver)
{
    std::mt19937 rng(3);
    const std::vector<Point> points = randomPoints(40, 2, rng);
    for (const std::size_t threshold : {std::size_t(100), std::size_t(10)})
    {
        Structure nn = makeStructure(2, threshold);
        for (const Point &p : points)
            nn.add(&p);
        ASSERT_EQ(nn.usesGnat(), threshold < points.size());
        const Point &gone = points[17];
        EXPECT_EQ(nn.nearest(&gone), &gone);
        EXPECT_TRUE(nn.remove(&gone));
        EXPECT_FALSE(nn.remove(&gone));
        EXPECT_EQ(nn.size(), points.size() - 1);
        EXPECT_NE(nn.nearest(&gone), &gone);
        std::vector<const Point *> rest;
        for (const Point &p : points)
            if (&p != &gone)
                rest.push_back(&p);
        EXPECT_EQ(nn.nearest(&gone), byDistance(rest, gone).front());
    }
}

TEST(EuclideanNearestNeighbors, ClearEmptiesItAndTheScanServesAgain)
{
    std::mt19937 rng(5);
    const std::vector<Point> points = randomPoints(30, 3, rng);
    Structure nn = makeStructure(3, 20);
    for (const Point &p : points)
        nn.add(&p);
    ASSERT_TRUE(nn.usesGnat());
    nn.clear();
    EXPECT_EQ(nn.size(), 0u);
    EXPECT_FALSE(nn.usesGnat());
    EXPECT_THROW(nn.nearest(&points[0]), ompl::Exception);
    std::vector<const Point *> k{&points[0]};
    nn.nearestK(&points[0], 3, k);
    EXPECT_TRUE(k.empty());
    nn.add(&points[4]);
    nn.add(&points[9]);
    EXPECT_EQ(nn.nearest(&points[4]), &points[4]);
    nn.nearestK(&points[9], 5, k);  // more asked for than held: all of them, nearest first
    EXPECT_EQ(k, (std::vector<const Point *>{&points[9], &points[4]}));
}
