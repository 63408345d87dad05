// Cost of the geometric queries every planner and controller relies on: one state check, one motion
// check (our exact capsule validator vs OMPL's DiscreteMotionValidator), a clearance lookup from the
// DistanceField2D vs World::distance, and the reference shortest path. Prints a table of medians over
// repeats; no assertions. Usage: geometry_benchmark [repeats]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include "bgonav/ompl_plugins/WorldValidity.h"
#include "bgonav/world/DistanceField2D.h"
#include "bgonav/world/OccupancyGrid.h"
#include "bgonav/world/VisibilityGraph.h"

namespace ob = ompl::base;
using bgonav::Box;
using bgonav::World;

namespace
{
    using Clock = std::chrono::steady_clock;

    /** \brief Median over `repeats` runs of the time per call of `batch` (which makes `calls` calls). */
    double medianSecondsPerCall(int repeats, std::size_t calls, const std::function<void()> &batch)
    {
        std::vector<double> samples;
        for (int r = 0; r < repeats; ++r)
        {
            const auto t0 = Clock::now();
            batch();
            samples.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / double(calls));
        }
        std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
        return samples[samples.size() / 2];
    }

    volatile double gSink = 0.0;  // keeps results alive

    struct Scene
    {
        std::string name;
        std::shared_ptr<World> world;
        double radius;
    };

    Scene randomBoxes(std::uint64_t seed)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(0.0, 95.0), size(1.0, 5.0);
        std::vector<Box> boxes;
        for (int i = 0; i < 100; ++i)
        {
            Box b;
            b.min = Eigen::Vector3d(u(rng), u(rng), 0.0);
            b.max = b.min + Eigen::Vector3d(size(rng), size(rng), 0.0);
            boxes.push_back(b);
        }
        Box bounds;
        bounds.max = Eigen::Vector3d(100, 100, 0);
        return {"100 random boxes, 100x100 m", std::make_shared<World>(2, bounds, boxes), 1.5};
    }

    Scene movingAi(const std::string &relative, double radius)
    {
        const std::string file = std::string(BGONAV_DATA_DIR) + "/" + relative;
        const bgonav::OccupancyGrid grid = bgonav::loadMovingAiMap(file, 1.0);
        auto boxes = bgonav::mergeOccupiedCells(grid);
        return {relative, std::make_shared<World>(2, grid.bounds(), std::move(boxes)), radius};
    }

    void runScene(const Scene &scene, int repeats)
    {
        const World &world = *scene.world;
        const Eigen::Vector3d extent = world.bounds().size();
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0, world.bounds().min.x());
        bounds.setLow(1, world.bounds().min.y());
        bounds.setHigh(0, world.bounds().max.x());
        bounds.setHigh(1, world.bounds().max.y());
        space->setBounds(bounds);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        bgonav::useWorld(si, scene.world, scene.radius);
        si->setup();
        ob::DiscreteMotionValidator discrete(si);

        std::mt19937_64 rng(1);
        std::uniform_real_distribution<double> ux(world.bounds().min.x(), world.bounds().max.x()),
            uy(world.bounds().min.y(), world.bounds().max.y()), angle(-M_PI, M_PI);
        const std::size_t n = 20000;
        std::vector<ob::State *> states, valid;
        for (std::size_t i = 0; i < n; ++i)
        {
            ob::State *s = si->allocState();
            auto *v = s->as<ob::RealVectorStateSpace::StateType>();
            v->values[0] = ux(rng);
            v->values[1] = uy(rng);
            states.push_back(s);
            if (si->isValid(s))
                valid.push_back(s);
        }
        // Motions from valid states, of the planners' default range (0.2 x extent) and of 5 m.
        auto makeMotions = [&](double length) {
            std::vector<std::pair<ob::State *, ob::State *>> motions;
            for (std::size_t i = 0; i < n; ++i)
            {
                ob::State *from = valid[i % valid.size()];
                ob::State *to = si->allocState();
                const double a = angle(rng);
                const auto *f = from->as<ob::RealVectorStateSpace::StateType>();
                auto *t = to->as<ob::RealVectorStateSpace::StateType>();
                t->values[0] = std::clamp(f->values[0] + length * std::cos(a), world.bounds().min.x(), world.bounds().max.x());
                t->values[1] = std::clamp(f->values[1] + length * std::sin(a), world.bounds().min.y(), world.bounds().max.y());
                motions.emplace_back(from, to);
            }
            return motions;
        };
        const double range = 0.2 * extent.head<2>().norm();
        const auto shortMotions = makeMotions(5.0), rangeMotions = makeMotions(range);

        const double stateCheck = medianSecondsPerCall(repeats, n, [&] {
            std::size_t k = 0;
            for (auto *s : states)
                k += si->isValid(s);
            gSink = gSink + double(k);
        });
        auto motionCost = [&](const std::vector<std::pair<ob::State *, ob::State *>> &motions,
                              const ob::MotionValidator &mv, double *acceptedFraction) {
            std::size_t accepted = 0;
            const double t = medianSecondsPerCall(repeats, motions.size(), [&] {
                accepted = 0;
                for (const auto &m : motions)
                    accepted += mv.checkMotion(m.first, m.second);
            });
            *acceptedFraction = double(accepted) / double(motions.size());
            return t;
        };
        double ourShortOk, ourRangeOk, discShortOk, discRangeOk;
        const auto &ours = *si->getMotionValidator();
        const double ourShort = motionCost(shortMotions, ours, &ourShortOk);
        const double ourRange = motionCost(rangeMotions, ours, &ourRangeOk);
        const double discShort = motionCost(shortMotions, discrete, &discShortOk);
        const double discRange = motionCost(rangeMotions, discrete, &discRangeOk);

        const double resolution = extent.x() > 200 ? 0.25 : 0.1;
        const auto b0 = Clock::now();
        const bgonav::DistanceField2D field(world, resolution);
        const double buildMs = std::chrono::duration<double, std::milli>(Clock::now() - b0).count();
        std::vector<Eigen::Vector3d> points;
        for (std::size_t i = 0; i < n; ++i)
            points.emplace_back(ux(rng), uy(rng), 0.0);
        const double fieldLookup = medianSecondsPerCall(repeats * 5, n, [&] {
            double sum = 0.0;
            for (const auto &p : points)
                sum += field.distance(p);
            gSink = gSink + sum;
        });
        const double exactDistance = medianSecondsPerCall(repeats, n, [&] {
            double sum = 0.0;
            for (const auto &p : points)
                sum += world.distance(p);
            gSink = gSink + sum;
        });
        double worstError = 0.0;
        for (const auto &p : points)
            worstError = std::max(worstError, std::abs(field.distance(p) - world.distance(p)));

        std::printf("\n## %s: %zu boxes after merging, query radius %.2f m\n", scene.name.c_str(),
                    world.obstacles().size(), scene.radius);
        std::printf("| query | median per call | note |\n|---|---|---|\n");
        std::printf("| state check (si->isValid) | %.3f us | %.0f%% of uniform states valid |\n", stateCheck * 1e6,
                    100.0 * valid.size() / n);
        std::printf("| motion, 5 m: WorldMotionValidator (capsule) | %.3f us | %.1f%% accepted |\n", ourShort * 1e6,
                    100 * ourShortOk);
        std::printf("| motion, 5 m: DiscreteMotionValidator | %.3f us | %.1f%% accepted |\n", discShort * 1e6,
                    100 * discShortOk);
        std::printf("| motion, %.1f m (0.2 x extent): WorldMotionValidator | %.3f us | %.1f%% accepted |\n", range,
                    ourRange * 1e6, 100 * ourRangeOk);
        std::printf("| motion, %.1f m: DiscreteMotionValidator | %.3f us | %.1f%% accepted |\n", range,
                    discRange * 1e6, 100 * discRangeOk);
        std::printf("| World::distance (FCL) | %.1f ns | exact |\n", exactDistance * 1e9);
        std::printf("| (DiscreteMotionValidator samples every %.2f m: 1%% of the extent, OMPL's default) | | |\n",
                    space->getLongestValidSegmentLength());
        std::printf("| DistanceField2D::distance (%.2f m) | %.1f ns | build %.1f ms, %dx%d samples, max error %.3f m |\n",
                    resolution, fieldLookup * 1e9, buildMs, field.width(), field.height(), worstError);

        if (world.obstacles().size() <= 200)
        {
            const Eigen::Vector3d s(0.5, 0.5, 0.0), g(world.bounds().max.x() - 0.5, world.bounds().max.y() - 0.5, 0.0);
            double length = 0.0, lower = 0.0;
            const double pathTime = medianSecondsPerCall(std::max(1, repeats / 2), 1, [&] {
                length = bgonav::shortestPathLength2D(world, s, g, scene.radius);
            });
            lower = bgonav::shortestPathLowerBound2D(world, s, g, scene.radius);
            std::printf("| shortestPathLength2D corner to corner | %.2f ms | length %.3f m (lower bound %.3f) |\n",
                        pathTime * 1e3, length, lower);
        }
        for (auto &m : shortMotions)
            si->freeState(m.second);
        for (auto &m : rangeMotions)
            si->freeState(m.second);
        for (auto *s : states)
            si->freeState(s);
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
    std::printf("# geometry_benchmark (median of %d repeats, 20000 queries each)\n", repeats);

    std::printf("\n## Moving AI 512x512 maps: boxes after mergeOccupiedCells (1 m cells)\n");
    std::printf("| map | occupied cells | boxes |\n|---|---|---|\n");
    for (const char *map : {"movingai/random/random512-10-0.map", "movingai/room/8room_000.map",
                            "movingai/maze/maze512-1-0.map", "movingai/street/Berlin_0_512.map",
                            "movingai/bg512/AR0011SR.map"})
    {
        const auto grid = bgonav::loadMovingAiMap(std::string(BGONAV_DATA_DIR) + "/" + map, 1.0);
        std::size_t occupied = 0;
        for (auto v : grid.occupied)
            occupied += v;
        std::printf("| %s | %zu | %zu |\n", map, occupied, bgonav::mergeOccupiedCells(grid).size());
    }

    runScene(randomBoxes(2026), repeats);
    runScene(movingAi("movingai/random/random512-10-0.map", 0.4), repeats);
    std::printf("%s", gSink == 12345.678 ? " " : "");
    return 0;
}
