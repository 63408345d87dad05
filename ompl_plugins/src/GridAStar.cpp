#include "bgonav/ompl_plugins/GridAStar.h"

bgonav::GridAStar::GridAStar(const ompl::base::SpaceInformationPtr &si) : GridSearch(si, "GridAStar", true)
{
}
