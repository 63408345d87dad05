// The t6-like family of `bgonav generate` (ScenarioGenerator.h): corridors of static boxes like
// maps/t6_fusion_dynamic.yaml, crossed by 5 m blocks at 2 m/s.
#include <algorithm>
#include <cmath>

#include "GeneratorRandom.h"

namespace bgonav::harness::generator
{
    namespace
    {
        constexpr double kSide = 100.0;
        constexpr double kBlock = 5.0;
        constexpr double kSpeed = 2.0;

        // One of the eight symmetries of the square [0, 100]^2.
        struct Symmetry
        {
            bool swapXY, mirrorX, mirrorY;

            Eigen::Vector2d apply(const Eigen::Vector2d &p) const
            {
                Eigen::Vector2d q = swapXY ? Eigen::Vector2d(p.y(), p.x()) : p;
                if (mirrorX)
                    q.x() = kSide - q.x();
                if (mirrorY)
                    q.y() = kSide - q.y();
                return centi(q);
            }
            Box apply(const Box &b) const
            {
                const Eigen::Vector2d p = apply(Eigen::Vector2d(b.min.head<2>())), q = apply(Eigen::Vector2d(b.max.head<2>()));
                return box2(std::min(p.x(), q.x()), std::min(p.y(), q.y()), std::max(p.x(), q.x()), std::max(p.y(), q.y()));
            }
        };

        // The canonical construction's numbers (before the symmetry): as T6, an east-west corridor
        // y in [y0, y1] above a bottom wall, a north-south corridor x in [xc0, xc1] between a large block and
        // an east block, and the goal beyond the large block's top ytop.
        struct Corridors
        {
            double y0, y1, xc0, xc1, ytop, xw0, xw1;
        };

        // A track across a corridor: the block goes along `axis` (0 = x, 1 = y) between lo and hi (the span the
        // whole box may cover), at the other coordinate `at`; its length is drawn between 8 m and all of the span.
        MovingObstacle across(Random &random, int axis, double lo, double hi, double at)
        {
            const double span = hi - lo - kBlock;
            const double length = random.uniform(std::min(8.0, span), span);
            const double begin = lo + 0.5 * kBlock + random.uniform(0.0, span - length);
            Eigen::Vector2d from, to;
            from[axis] = begin;
            to[axis] = begin + length;
            from[1 - axis] = to[1 - axis] = at;
            if (random.chance(0.5))
                std::swap(from, to);
            return patrol(random, kBlock, from, to, kSpeed);
        }

        std::optional<Box> pillar(Random &random, const Corridors &c)
        {
            const double w = random.uniform(4.0, 6.0), h = random.uniform(4.0, 8.0);
            const double x = c.xc0 + random.uniform(0.3, 0.7) * (c.xc1 - c.xc0) - 0.5 * w;
            const double y = random.uniform(c.y1 + 10.0, c.ytop - 10.0 - h);
            // One side must leave a passage of 4 m (more than the global planner's 3 m diameter).
            if (std::max(x - c.xc0, c.xc1 - x - w) < 4.0)
                return std::nullopt;
            return box2(x, y, x + w, y + h);
        }

        std::vector<MovingObstacle> corridorMovers(Random &random, const Corridors &c, const Eigen::Vector2d &goal,
                                                   const std::vector<Box> &statics)
        {
            std::vector<MovingObstacle> movers;
            const double x1 = random.uniform(std::max(c.xw0, 12.0), c.xw1 - 2.0);
            movers.push_back(across(random, 1, c.y0 + 0.5, c.y1 - 0.5, x1));
            for (int attempt = 0; attempt < 50; ++attempt)
            {
                const MovingObstacle o = across(random, 0, c.xc0 + 0.5, c.xc1 - 0.5, random.uniform(c.y1 + 6.0, c.ytop - 4.0));
                if (std::all_of(statics.begin(), statics.end(), [&](const Box &b) { return boxTrackDistance(b, o) >= 1.0; }))
                {
                    movers.push_back(o);
                    break;
                }
            }
            if (random.chance(0.5))
            {
                if (c.xc0 - goal.x() >= 14.0)  // room in the top corridor, between the goal and the turn
                    movers.push_back(across(random, 1, c.ytop + 0.5, kSide - 0.5, random.uniform(goal.x() + 9.0, c.xc0 - 2.5)));
                else
                    movers.push_back(across(random, 1, c.y0 + 0.5, c.y1 - 0.5,
                                            x1 < 0.5 * (c.xw0 + c.xw1) ? random.uniform(x1 + 10.0, c.xc0 + 2.0)
                                                                       : random.uniform(12.0, x1 - 10.0)));
            }
            return movers;
        }
    }  // namespace

    std::optional<GeneratedLayout> drawT6Like(Random &random)
    {
        const FamilyProfile &profile = familyProfile(ScenarioFamily::T6Like);
        const Symmetry symmetry{random.chance(0.5), random.chance(0.5), random.chance(0.5)};
        Corridors c{};
        c.y0 = random.uniform(5.0, 9.0);
        c.y1 = c.y0 + random.uniform(16.0, 24.0);
        c.xc0 = random.uniform(48.0, 58.0);
        c.xc1 = c.xc0 + random.uniform(14.0, 20.0);
        c.ytop = random.uniform(74.0, 84.0);
        c.xw0 = random.uniform(6.0, 10.0);
        c.xw1 = c.xc0 - random.uniform(6.0, 12.0);
        const Eigen::Vector2d start(random.uniform(0.0, 3.0), random.uniform(0.0, 3.0));
        const Eigen::Vector2d goal(random.uniform(30.0, c.xc0 - 3.0), random.uniform(c.ytop + 4.0, 97.0));

        std::vector<Box> boxes{box2(c.xw0, 0.0, c.xw1, c.y0), box2(0.0, c.y1, c.xc0, c.ytop),
                               box2(c.xc1, c.y1, kSide, kSide)};
        if (random.chance(0.7))
            if (const auto p = pillar(random, c))
                boxes.push_back(*p);
        std::vector<MovingObstacle> movers = corridorMovers(random, c, goal, boxes);
        if (movers.size() < 2)
            return std::nullopt;

        GeneratedLayout layout;
        layout.family = ScenarioFamily::T6Like;
        layout.boundsMax = Eigen::Vector2d(kSide, kSide);
        layout.start = symmetry.apply(start);
        layout.goal = symmetry.apply(goal);
        for (const Box &b : boxes)
            layout.boxes.push_back(symmetry.apply(b));
        for (MovingObstacle o : movers)
        {
            o.from = symmetry.apply(o.from);
            o.to = symmetry.apply(o.to);
            if (trackDistance(o, layout.start) < profile.trackClearance ||
                trackDistance(o, layout.goal) < profile.trackClearance)
                return std::nullopt;
            layout.movers.push_back(o);
        }
        return layout;
    }
}  // namespace bgonav::harness::generator
