#pragma once

#include "bgonav/ompl_plugins/GridSearch.h"

namespace bgonav
{
    /**
       @anchor bgonavGridAStar
       @par Short description
       A* on a lattice anchored at the start (8-connected in 2D, 26-connected in 3D, no corner cutting),
       with the Euclidean distance to the goal as heuristic; see GridSearch. Parameter: `resolution`
       (metres, 0 = 1 % of the longest side of the bounds).
       @par External documentation
       P. E. Hart, N. J. Nilsson, B. Raphael, IEEE Trans. SSC 4(2):100-107, 1968.
       DOI: 10.1109/TSSC.1968.300136
    */
    /** \brief Lattice A* */
    class GridAStar : public GridSearch
    {
    public:
        explicit GridAStar(const ompl::base::SpaceInformationPtr &si);
    };
}  // namespace bgonav
