#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "bgonav/harness/MovingObstacle.h"
#include "bgonav/world/Geometry.h"

namespace bgonav::harness
{
    /** \brief The scenario families of `bgonav generate` (docs/controller_families.md):
        - t4-like: layouts of the kind of maps/t4_dynamic_small.yaml (10-14 x 10 m, 3-5 moving blocks of
          0.6-1.0 m patrolling straight 3-7 m tracks at 0.3-0.7 m/s across the start-goal line, tracks at
          least 1.5 m from start and goal, 0-2 static blocks, T4's UAV and controller parameters). Every fourth
          layout (index 3, 7, ...) rings the start with two tracks that close it in against the map's corner:
          the UAV must cross a track to leave (the freezing case of issue 20).
        - t6-like: 100 x 100 m with corridors of static boxes like maps/t6_fusion_dynamic.yaml (an east-west
          corridor, a north-south corridor with a pillar or none, the goal beyond), 2-3 blocks of 5 m moving at
          2 m/s across the corridors, T6's UAV and controller parameters; each layout is one of the eight
          symmetries of the square applied to that construction.
        Both carry sim.time_limit 120 s, which leaves room to wait for gaps. */
    enum class ScenarioFamily
    {
        T4Like,
        T6Like
    };

    /** \brief "t4-like" or "t6-like"; anything else is an InputError naming the field and the known names. */
    ScenarioFamily parseScenarioFamily(const std::string &name, const std::string &field = "FAMILY");
    std::string familyName(ScenarioFamily family);
    std::vector<std::string> familyNames();

    /** \brief The fixed part of a family's files: the UAV, the controller's parameters, sensor and sim. */
    struct FamilyProfile
    {
        double uavRadius;
        double inflation;   ///< added to the radius by the global planner
        double cellSize;
        double maxSpeed, maxYawRate, maxAccel, maxYawAccel;
        std::vector<std::pair<std::string, std::string>> local;  ///< the `local:` block, in file order
        double sensorRange;
        double dt;
        double goalTolerance;
        double timeLimit;
        double trackClearance;  ///< m, least distance from start and goal to any track (the box swept along it)
    };
    const FamilyProfile &familyProfile(ScenarioFamily family);

    /** \brief One generated layout, with every number as written to its file (rounded to 0.01 m, 0.01 m/s and
        0.001 of a cycle), so that what was checked is what is loaded. */
    struct GeneratedLayout
    {
        ScenarioFamily family{ScenarioFamily::T4Like};
        int index{0};
        std::uint64_t seed{0};        ///< the generator seed the layout was drawn with (with its index)
        Eigen::Vector2d boundsMin{Eigen::Vector2d::Zero()};
        Eigen::Vector2d boundsMax{Eigen::Vector2d::Zero()};
        std::vector<Box> boxes;       ///< static obstacles
        Eigen::Vector2d start{Eigen::Vector2d::Zero()};
        Eigen::Vector2d goal{Eigen::Vector2d::Zero()};
        std::vector<MovingObstacle> movers;  ///< back and forth
        bool startRinged{false};      ///< t4-like: two tracks close the start in (see ScenarioFamily)
        int attempts{0};              ///< draws until every constraint held
    };

    /** \brief Layout `index` of the family for generator seed `seed`. Layouts are independent of each other
        (layout i is the same whatever the count asked for) and depend only on (family, seed, index): the
        randomness is std::mt19937_64 with the generator's own mapping to numbers, so the same arguments give
        the same layout on every platform. Every layout satisfies its family's constraints, has its start and
        goal free and a static path between them (a grid search at the global planner's radius). */
    GeneratedLayout generateLayout(ScenarioFamily family, std::uint64_t seed, int index);

    /** \brief The scenario file of a layout (the format of maps/README.md), headed by a comment with the
        command that made it. */
    std::string layoutYaml(const GeneratedLayout &layout);

    /** \brief "t4-like_0007.yaml". */
    std::string generatedFileName(ScenarioFamily family, int index);

    /** \brief Writes layouts 0..count-1 into `directory` (created if missing) and returns the files' paths.
        Throws InputError for count < 1 or a directory that cannot be made or written. */
    std::vector<std::string> writeGeneratedScenarios(ScenarioFamily family, int count, std::uint64_t seed,
                                                     const std::string &directory);

    /** \brief True when a disc of `radius` can go from start to goal among the boxes inside the bounds: a
        breadth-first search over a grid of `cell` metres whose moves are checked as swept segments
        (World::isSegmentFree). A false "no" is possible in passages narrower than a cell, never a false
        "yes". */
    bool staticPathExists(const Eigen::Vector2d &boundsMin, const Eigen::Vector2d &boundsMax,
                          const std::vector<Box> &boxes, const Eigen::Vector2d &start, const Eigen::Vector2d &goal,
                          double radius, double cell);

    /** \brief Distance from point p to everything the mover's box covers along its segment (its track). */
    double trackDistance(const MovingObstacle &mover, const Eigen::Vector2d &p);
}  // namespace bgonav::harness
