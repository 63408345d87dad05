// The t4-like family of `bgonav generate` (ScenarioGenerator.h): layouts of the kind of maps/t4_dynamic_small.yaml.
#include <algorithm>
#include <cmath>

#include "GeneratorRandom.h"

namespace bgonav::harness::generator
{
    namespace
    {
        constexpr double kHeight = 10.0;
        // Draws aim a little inside the family's ranges, so that rounding to 0.01 keeps them inside.
        constexpr double kSlack = 0.02;

        struct Frame
        {
            double width;
            bool mirrorX, mirrorY;

            Eigen::Vector2d place(const Eigen::Vector2d &p) const
            {
                return {mirrorX ? width - p.x() : p.x(), mirrorY ? kHeight - p.y() : p.y()};
            }
        };

        bool clearOfEnds(const MovingObstacle &o, const Eigen::Vector2d &start, const Eigen::Vector2d &goal,
                         double clearance)
        {
            return trackDistance(o, start) >= clearance + kSlack && trackDistance(o, goal) >= clearance + kSlack;
        }

        // A block patrolling a track that crosses the start-goal line somewhere in its middle part.
        std::optional<MovingObstacle> crossingMover(Random &random, const Frame &frame, const Eigen::Vector2d &start,
                                                    const Eigen::Vector2d &goal, double clearance)
        {
            const Eigen::Vector2d line = goal - start;
            const Eigen::Vector2d normal = Eigen::Vector2d(-line.y(), line.x()).normalized();
            for (int attempt = 0; attempt < 200; ++attempt)
            {
                const Eigen::Vector2d centre = start + random.uniform(0.2, 0.8) * line + random.uniform(-1.5, 1.5) * normal;
                const double angle = random.chance(0.5) ? (random.chance(0.5) ? 0.0 : M_PI / 2.0) : random.uniform(0.0, M_PI);
                const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
                const double length = random.uniform(3.0 + kSlack, 7.0 - kSlack);
                const double side = random.uniform(0.6 + kSlack, 1.0 - kSlack);
                const double speed = random.uniform(0.3 + kSlack, 0.7 - kSlack);
                const MovingObstacle o = patrol(random, side, centre - 0.5 * length * dir, centre + 0.5 * length * dir, speed);
                if (trackInside(o, {0.0, 0.0}, {frame.width, kHeight}) && clearOfEnds(o, start, goal, clearance))
                    return o;
            }
            return std::nullopt;
        }

        // Two tracks that close the start in against the corner (0, 0) of the canonical frame: a vertical one
        // from the bottom edge up past a horizontal one from the left edge, each 1.5-2.5 m from the start.
        std::vector<MovingObstacle> ringMovers(Random &random, const Eigen::Vector2d &start)
        {
            const double side1 = random.uniform(0.6 + kSlack, 1.0 - kSlack), h1 = 0.5 * side1;
            const double side2 = random.uniform(0.6 + kSlack, 1.0 - kSlack), h2 = 0.5 * side2;
            const double xv = start.x() + h1 + random.uniform(1.5 + 2.0 * kSlack, 2.5);
            const double yh = start.y() + h2 + random.uniform(1.5 + 2.0 * kSlack, 2.5);
            // Each track reaches 0.3 m beyond the other one's far side, so that the ring has no gap.
            const double length1 = random.uniform(std::max(3.0 + kSlack, yh + h2 + 0.3 - 2.0 * h1), 7.0 - kSlack);
            const double length2 = random.uniform(std::max(3.0 + kSlack, xv + h1 + 0.3 - 2.0 * h2), 7.0 - kSlack);
            const double speed1 = random.uniform(0.3 + kSlack, 0.7 - kSlack);
            const double speed2 = random.uniform(0.3 + kSlack, 0.7 - kSlack);
            return {patrol(random, side1, {xv, h1 + 0.01}, {xv, h1 + 0.01 + length1}, speed1),
                    patrol(random, side2, {h2 + 0.01, yh}, {h2 + 0.01 + length2, yh}, speed2)};
        }

        std::optional<Box> staticBlock(Random &random, const GeneratedLayout &layout, double keepOut)
        {
            for (int attempt = 0; attempt < 200; ++attempt)
            {
                const double w = random.uniform(0.5, 2.0), h = random.uniform(0.5, 2.0);
                const double x = random.uniform(0.0, layout.boundsMax.x() - w), y = random.uniform(0.0, kHeight - h);
                const Box b = box2(x, y, x + w, y + h);
                const auto clear = [&](const Eigen::Vector2d &p) {
                    const Eigen::Vector2d lo = b.min.head<2>(), hi = b.max.head<2>();
                    return (p.cwiseMax(lo).cwiseMin(hi) - p).norm() >= keepOut;
                };
                const bool offTracks = std::all_of(layout.movers.begin(), layout.movers.end(),
                                                   [&](const MovingObstacle &o) { return boxTrackDistance(b, o) >= 0.3; });
                if (clear(layout.start) && clear(layout.goal) && offTracks)
                    return b;
            }
            return std::nullopt;
        }
    }  // namespace

    std::optional<GeneratedLayout> drawT4Like(Random &random, bool ringStart)
    {
        const FamilyProfile &profile = familyProfile(ScenarioFamily::T4Like);
        const Frame frame{centi(random.uniform(10.0, 14.0)), random.chance(0.5), random.chance(0.5)};
        GeneratedLayout layout;
        layout.family = ScenarioFamily::T4Like;
        layout.boundsMax = Eigen::Vector2d(frame.width, kHeight);
        layout.startRinged = ringStart;

        // Canonical frame: start on the left, goal on the right; mirrored at the end.
        Eigen::Vector2d start = ringStart ? Eigen::Vector2d(random.uniform(0.0, 1.0), random.uniform(0.0, 1.0))
                                          : Eigen::Vector2d(random.uniform(0.0, 1.5), random.uniform(0.0, kHeight));
        Eigen::Vector2d goal(frame.width - random.uniform(0.0, 1.5),
                             ringStart ? random.uniform(5.0, kHeight) : random.uniform(0.0, kHeight));
        start = centi(start);
        goal = centi(goal);
        if ((goal - start).norm() < 8.0)
            return std::nullopt;

        const int moverCount = random.integer(3, 5);
        if (ringStart)
            layout.movers = ringMovers(random, start);
        while (int(layout.movers.size()) < moverCount)
        {
            const auto o = crossingMover(random, frame, start, goal, profile.trackClearance);
            if (!o)
                return std::nullopt;
            layout.movers.push_back(*o);
        }
        layout.start = start;
        layout.goal = goal;
        const int staticCount = random.integer(0, 2);
        for (int i = 0; i < staticCount; ++i)
        {
            const auto b = staticBlock(random, layout, profile.uavRadius + profile.inflation + 0.5);
            if (!b)
                return std::nullopt;
            layout.boxes.push_back(*b);
        }

        layout.start = centi(frame.place(start));
        layout.goal = centi(frame.place(goal));
        for (MovingObstacle &o : layout.movers)
        {
            o.from = centi(frame.place(o.from));
            o.to = centi(frame.place(o.to));
        }
        for (Box &b : layout.boxes)
        {
            const Eigen::Vector2d p = frame.place(b.min.head<2>()), q = frame.place(b.max.head<2>());
            b = box2(std::min(p.x(), q.x()), std::min(p.y(), q.y()), std::max(p.x(), q.x()), std::max(p.y(), q.y()));
        }
        return layout;
    }
}  // namespace bgonav::harness::generator
