#include "bgonav/ompl_plugins/GridDijkstra.h"

bgonav::GridDijkstra::GridDijkstra(const ompl::base::SpaceInformationPtr &si)
  : GridSearch(si, "GridDijkstra", false)
{
}
