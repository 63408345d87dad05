// Cost of one nearest-neighbour query in the trees of BGO-RRT-Connect: bgonav::EuclideanNearestNeighbors
// (a contiguous scan up to its threshold, then a GNAT) against OMPL's NearestNeighborsGNATNoThreadSafety (what
// OMPL's planners and SelfConfig choose for a metric space), both fed the same uniform random points and
// queries, in 2D and 3D, nearest() and nearestK(7). The scan is run with its threshold lifted, so that its cost
// is seen past the default hand-over too. Prints ns per query, medians over repeats; no assertions.
// Usage: nearest_neighbors_benchmark [repeats]

#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>  // before OMPL 1.5.2's GNAT header, which uses std::cout without it
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

#include "bgonav/ompl_plugins/EuclideanNearestNeighbors.h"

namespace
{
    using Clock = std::chrono::steady_clock;
    using Point = std::vector<double>;

    volatile std::size_t gSink = 0;

    double euclidean(const Point *a, const Point *b)
    {
        double sum = 0.;
        for (std::size_t i = 0; i < a->size(); ++i)
            sum += ((*a)[i] - (*b)[i]) * ((*a)[i] - (*b)[i]);
        return std::sqrt(sum);
    }

    /** Median ns per query over `repeats` batches of every query. */
    double nsPerQuery(const ompl::NearestNeighbors<const Point *> &nn, const std::vector<Point> &queries,
                      std::size_t k, int repeats)
    {
        std::vector<double> samples;
        std::vector<const Point *> out;
        for (int r = 0; r < repeats; ++r)
        {
            const auto t0 = Clock::now();
            for (const Point &q : queries)
            {
                if (k == 1)
                    gSink = gSink + reinterpret_cast<std::size_t>(nn.nearest(&q));
                else
                {
                    nn.nearestK(&q, k, out);
                    gSink = gSink + out.size();
                }
            }
            samples.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count() /
                              double(queries.size()));
        }
        std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
        return samples[samples.size() / 2];
    }
}  // namespace

int main(int argc, char **argv)
{
    const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 15;
    const std::vector<std::size_t> sizes{16, 32, 64, 128, 256, 384, 512, 1024, 2048, 4096};
    std::printf("Nearest-neighbour query cost (ns per query, median of %d batches of 2000 queries; uniform points "
                "in a cube of side 512)\n\n",
                repeats);
    std::printf("| dim | k | n | GNAT | scan | scan / GNAT | EuclideanNearestNeighbors (threshold %zu) | its / GNAT |\n",
                bgonav::EuclideanNearestNeighbors<const Point *>::kDefaultGnatThreshold);
    std::printf("|---|---|---|---|---|---|---|---|\n");
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> uniform(0., 512.);
    for (unsigned int dim : {2u, 3u})
        for (std::size_t k : {std::size_t(1), std::size_t(7)})
            for (std::size_t n : sizes)
            {
                std::vector<Point> points(n, Point(dim)), queries(2000, Point(dim));
                for (auto *set : {&points, &queries})
                    for (Point &p : *set)
                        for (double &c : p)
                            c = uniform(rng);
                auto coordinates = [](const Point *const &p) { return p->data(); };
                ompl::NearestNeighborsGNATNoThreadSafety<const Point *> gnat;
                bgonav::EuclideanNearestNeighbors<const Point *> scan(dim, coordinates,
                                                                      std::numeric_limits<std::size_t>::max());
                bgonav::EuclideanNearestNeighbors<const Point *> hybrid(dim, coordinates);
                for (ompl::NearestNeighbors<const Point *> *nn :
                     std::initializer_list<ompl::NearestNeighbors<const Point *> *>{&gnat, &scan, &hybrid})
                {
                    nn->setDistanceFunction(euclidean);
                    // One at a time, as a tree grows.
                    for (const Point &p : points)
                        nn->add(&p);
                }
                const double g = nsPerQuery(gnat, queries, k, repeats);
                const double s = nsPerQuery(scan, queries, k, repeats);
                const double h = nsPerQuery(hybrid, queries, k, repeats);
                std::printf("| %u | %zu | %zu | %.0f | %.0f | %.2f | %.0f | %.2f |\n", dim, k, n, g, s, s / g, h, h / g);
            }
    return 0;
}
