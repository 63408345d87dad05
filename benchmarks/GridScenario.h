// The scenario the planners see on a Moving AI grid map, shared by the benchmarks that plan on such maps.
#pragma once

#include <string>

#include "bgonav/world/OccupancyGrid.h"
#include "bgonav/world/Scenario.h"

namespace bgonav::benchmark
{
    /** The grid's blocked cells merged into boxes (1 cell = 1 m), a point UAV without inflation, and the grid
        itself kept for the audits; file names the map in messages. */
    inline bgonav::Scenario gridScenario(const bgonav::OccupancyGrid &grid, const std::string &file)
    {
        bgonav::Scenario scenario;
        scenario.file = file;
        scenario.dimension = 2;
        scenario.bounds = grid.bounds();
        scenario.boxes = bgonav::mergeOccupiedCells(grid);
        scenario.uavRadius = 0.0;
        scenario.inflation = 0.0;
        scenario.grid = grid;
        return scenario;
    }
}  // namespace bgonav::benchmark
