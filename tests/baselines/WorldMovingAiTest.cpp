// GridAStar / GridDijkstra on Moving AI maps loaded through the world module (loadMovingAiMap +
// mergeOccupiedCells + bgonav::World, FCL): the lattice lengths must still be the octile optima, so the
// world's exact segment test (touching counts) forbids corner cutting exactly like the octile rules.
// The OMPL wrappers here are test-local thin adapters over World::isFree / isSegmentFree.

#include <gtest/gtest.h>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/util/Console.h>

#include "bgonav/ompl_plugins/GridAStar.h"
#include "bgonav/ompl_plugins/GridDijkstra.h"
#include "bgonav/world/OccupancyGrid.h"
#include "bgonav/world/World.h"
#include "TestWorlds.h"

namespace ob = ompl::base;

namespace
{
    constexpr double radius = 1e-3;

    Eigen::Vector3d at(const ob::State *s)
    {
        const auto *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return {v[0], v[1], 0.0};
    }

    class FclChecker : public ob::StateValidityChecker
    {
    public:
        FclChecker(const ob::SpaceInformationPtr &si, const bgonav::World &w) : ob::StateValidityChecker(si), w_(w)
        {
        }
        bool isValid(const ob::State *s) const override
        {
            return w_.inBounds(at(s)) && w_.isFree(at(s), radius);
        }

    private:
        const bgonav::World &w_;
    };

    class FclMotion : public ob::MotionValidator
    {
    public:
        FclMotion(const ob::SpaceInformationPtr &si, const bgonav::World &w) : ob::MotionValidator(si), w_(w)
        {
        }
        bool checkMotion(const ob::State *a, const ob::State *b) const override
        {
            return si_->isValid(b) && w_.isSegmentFree(at(a), at(b), radius);
        }
        bool checkMotion(const ob::State *a, const ob::State *b, std::pair<ob::State *, double> &) const override
        {
            return checkMotion(a, b);
        }

    private:
        const bgonav::World &w_;
    };

    void runMap(const std::string &map, const std::string &scen, std::size_t perFile)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const std::string dir = std::string(BGONAV_DATA_DIR) + "/movingai/";
        const bgonav::OccupancyGrid grid = bgonav::loadMovingAiMap(dir + map, 1.0);
        const bgonav::World world(2, grid.bounds(), bgonav::mergeOccupiedCells(grid));
        auto si = testworlds::makeSpace(2, {0, 0, 0}, {double(grid.width), double(grid.height), 0});
        si->setStateValidityChecker(std::make_shared<FclChecker>(si, world));
        si->setMotionValidator(std::make_shared<FclMotion>(si, world));
        si->setup();

        auto all = testworlds::loadScenarios(dir + scen);
        std::stable_sort(all.begin(), all.end(), [](const auto &a, const auto &b) { return a.bucket > b.bucket; });
        // the largest buckets, and every 10th problem of the rest
        std::vector<testworlds::Scenario> picked(all.begin(), all.begin() + std::min(perFile / 2, all.size()));
        for (std::size_t i = perFile / 2; i < all.size() && picked.size() < perFile; i += std::max<std::size_t>(1, all.size() / perFile))
            picked.push_back(all[i]);
        for (const auto &s : picked)
        {
            SCOPED_TRACE(scen + " bucket " + std::to_string(s.bucket));
            const Eigen::Vector2d a = bgonav::movingAiCellCenter(grid, s.sx, s.sy);
            const Eigen::Vector2d b = bgonav::movingAiCellCenter(grid, s.gx, s.gy);
            const double tol = std::max(1e-6 * s.optimal, s.printedTolerance);
            std::uint64_t expanded[2] = {0, 0};
            for (int k = 0; k < 2; ++k)
            {
                const testworlds::LatticeResult r =
                    k == 0 ? testworlds::runLattice<bgonav::GridAStar>(si, {a.x(), a.y(), 0}, {b.x(), b.y(), 0})
                           : testworlds::runLattice<bgonav::GridDijkstra>(si, {a.x(), a.y(), 0}, {b.x(), b.y(), 0});
                ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
                EXPECT_NEAR(r.length, s.optimal, tol);
                expanded[k] = r.expanded;
            }
            EXPECT_GE(expanded[1], expanded[0]);
        }
    }
}  // namespace

TEST(GridSearchOnWorld, Random32)
{
    runMap("mapf/random-32-32-20.map", "mapf/random-32-32-20-random-1.scen", 6);
}

TEST(GridSearchOnWorld, Den312d)
{
    runMap("dao/den312d.map", "dao/den312d.map.scen", 6);
}
