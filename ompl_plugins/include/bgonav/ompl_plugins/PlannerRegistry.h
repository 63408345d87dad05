#pragma once

#include <string>
#include <vector>

#include <ompl/base/Planner.h>

namespace bgonav
{
    /** \brief One row of the planner table: the name users type and how to build that planner. */
    struct PlannerEntry
    {
        std::string name;
        std::string description;
        ompl::base::PlannerAllocator allocate;
    };

    /** \brief The table of planners known by name, in the order plannerNames() lists them. Each row is one
        entry in PlannerRegistry.cpp; new planners are added as new rows. */
    const std::vector<PlannerEntry> &plannerTable();

    /** \brief Builds the planner called name ("bgo-rrt", "bgo-rrt-connect", "rrt", "rrt-connect", "rrt-star",
        "prm", "bit-star", ...) on si, with its default parameters. An unknown name throws
        bgonav::InputError("", "planner", "unknown planner 'x'; expected one of: ..."). */
    ompl::base::PlannerPtr allocatePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

    /** \brief The names allocatePlanner() accepts. */
    std::vector<std::string> plannerNames();
}  // namespace bgonav
