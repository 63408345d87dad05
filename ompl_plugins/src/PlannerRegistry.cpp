#include "bgonav/ompl_plugins/PlannerRegistry.h"

#include <memory>

#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "bgonav/ompl_plugins/APFRRT.h"
#include "bgonav/ompl_plugins/AntColony.h"
#include "bgonav/ompl_plugins/BGORRT.h"
#include "bgonav/ompl_plugins/BGORRTConnect.h"
#include "bgonav/ompl_plugins/GridAStar.h"
#include "bgonav/ompl_plugins/GridDijkstra.h"
#include "bgonav/world/Errors.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    template <typename PlannerT>
    ob::PlannerAllocator make()
    {
        return [](const ob::SpaceInformationPtr &si) -> ob::PlannerPtr { return std::make_shared<PlannerT>(si); };
    }
}  // namespace

const std::vector<bgonav::PlannerEntry> &bgonav::plannerTable()
{
    static const std::vector<PlannerEntry> table{
        {"bgo-rrt", "BGO-RRT: goal-attracted RRT + greedy pruning + B-spline (thesis ch. 3)", make<BGORRT>()},
        {"bgo-rrt-connect", "BGO-RRT-Connect: attracted bidirectional RRT + pruning + B-spline (thesis 4.2)",
         make<BGORRTConnect>()},
        {"rrt", "OMPL RRT", make<og::RRT>()},
        {"rrt-connect", "OMPL RRTConnect", make<og::RRTConnect>()},
        {"rrt-star", "OMPL RRT*", make<og::RRTstar>()},
        {"prm", "OMPL PRM", make<og::PRM>()},
        {"bit-star", "OMPL BIT*", make<og::BITstar>()},
        {"astar", "Lattice A* (8/26-connected, no corner cutting; resolution param)", make<GridAStar>()},
        {"dijkstra", "Lattice Dijkstra (same lattice as astar)", make<GridDijkstra>()},
        {"aco", "Ant colony optimisation (Ant System) on the astar lattice", make<AntColony>()},
        {"apf-rrt", "APF-RRT: RRT steered by the artificial potential field (thesis ref. [57])", make<APFRRT>()},
    };
    return table;
}

std::vector<std::string> bgonav::plannerNames()
{
    std::vector<std::string> names;
    for (const auto &entry : plannerTable())
        names.push_back(entry.name);
    return names;
}

ob::PlannerPtr bgonav::allocatePlanner(const std::string &name, const ob::SpaceInformationPtr &si)
{
    for (const auto &entry : plannerTable())
        if (entry.name == name)
            return entry.allocate(si);
    const std::vector<std::string> names = plannerNames();
    throw InputError("", "planner", "unknown planner '" + name + "'" + didYouMean(name, names) + "; expected one of: " +
                                        joinNames(names));
}
