#pragma once

#include "bgonav/ompl_plugins/GridSearch.h"

namespace bgonav
{
    /**
       @anchor bgonavGridDijkstra
       @par Short description
       Dijkstra's algorithm on the same lattice as GridAStar (no heuristic: it expands uniformly by cost
       from the start until the goal is reached); see GridSearch. Parameter: `resolution`.
       @par External documentation
       E. W. Dijkstra, A note on two problems in connexion with graphs, Numer. Math. 1:269-271, 1959.
       DOI: 10.1007/BF01386390
    */
    /** \brief Lattice Dijkstra */
    class GridDijkstra : public GridSearch
    {
    public:
        explicit GridDijkstra(const ompl::base::SpaceInformationPtr &si);
    };
}  // namespace bgonav
