#pragma once

// The scenario generator's random numbers and the pieces its families share (private to harness/scenarios).

#include <cmath>
#include <cstdint>
#include <optional>
#include <random>

#include <Eigen/Core>

#include "bgonav/harness/ScenarioGenerator.h"

namespace bgonav::harness::generator
{
    /** \brief Uniform numbers from std::mt19937_64 with a mapping of our own: the engine's output sequence is
        fixed by the standard, std::uniform_real_distribution's mapping is not, so this keeps generated files
        byte-identical across standard libraries. */
    class Random
    {
    public:
        explicit Random(std::uint64_t seed) : engine_(seed) {}

        /** \brief [0, 1) from the top 53 bits. */
        double unit() { return double(engine_() >> 11) * (1.0 / 9007199254740992.0); }
        double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
        /** \brief An integer in [lo, hi]. */
        int integer(int lo, int hi) { return lo + int(unit() * double(hi - lo + 1)); }
        bool chance(double p) { return unit() < p; }

    private:
        std::mt19937_64 engine_;
    };

    /** \brief SplitMix64 finaliser: spreads (seed, index) into independent engine seeds. */
    inline std::uint64_t mix(std::uint64_t x)
    {
        x += 0x9e3779b97f4a7c15ULL;
        x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
        x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
        return x ^ (x >> 31);
    }

    /** \brief Rounded to 0.01: the precision of every length and speed written. */
    inline double centi(double x) { return std::round(x * 100.0) / 100.0; }
    inline Eigen::Vector2d centi(const Eigen::Vector2d &p) { return {centi(p.x()), centi(p.y())}; }

    inline Box box2(double xmin, double ymin, double xmax, double ymax)
    {
        Box b;
        b.min = Eigen::Vector3d(centi(xmin), centi(ymin), 0.0);
        b.max = Eigen::Vector3d(centi(xmax), centi(ymax), 0.0);
        return b;
    }

    /** \brief A back-and-forth mover with rounded numbers and a random phase in [0, 1) to 0.001. */
    inline MovingObstacle patrol(Random &random, double side, const Eigen::Vector2d &from, const Eigen::Vector2d &to,
                                 double speed)
    {
        MovingObstacle o;
        o.size = Eigen::Vector2d(centi(side), centi(side));
        o.from = centi(from);
        o.to = centi(to);
        o.speed = centi(speed);
        o.phase = std::floor(random.unit() * 1000.0) / 1000.0;
        return o;
    }

    /** \brief Distance between a static box and a mover's track (0 when they overlap). */
    double boxTrackDistance(const Box &box, const MovingObstacle &mover);
    /** \brief The mover's track lies inside the bounds (the box along its whole segment). */
    bool trackInside(const MovingObstacle &mover, const Eigen::Vector2d &lo, const Eigen::Vector2d &hi);

    /** \brief One draw of a family's layout (bounds, boxes, start, goal, movers); nullopt when a constraint of
        the family could not be met on this draw (the caller draws again from the same stream). The static path
        is checked by the caller. */
    std::optional<GeneratedLayout> drawT4Like(Random &random, bool ringStart);
    std::optional<GeneratedLayout> drawT6Like(Random &random);
}  // namespace bgonav::harness::generator
