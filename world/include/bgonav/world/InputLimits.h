#pragma once

#include <cstddef>
#include <string>

namespace bgonav
{
    /** \brief Bounds on the work and memory one input may ask for. Every size read from a file or a flag (map
        headers, voxel counts, distance-field cells, simulation steps, obstacle lists, file lengths) is checked
        against them before anything is allocated or looped over, so that a typo or a hostile file gives an error
        instead of exhausting the machine. A scenario raises them with its `limits:` section (maps/README.md,
        "Limits"); the defaults suit every map and scenario shipped with the project many times over. */
    struct InputLimits
    {
        double maxCells{1e8};        ///< `limits.max_cells`: grid cells, voxels or distance-field cells (one byte+ each)
        double maxSteps{1e6};        ///< `limits.max_steps`: simulation steps of one run (time limit / dt)
        double maxBoxes{1e5};        ///< `limits.max_boxes`: entries of a scenario's `boxes:` list
        double maxFileBytes{1e9};    ///< `limits.max_file_bytes`: bytes of one scenario or map file read whole
        double maxTurnsPerStep{1e3}; ///< `limits.max_turns_per_step`: turning points of a mover within one step
    };

    /** \brief Smallest and largest lengths (metres) a coordinate, extent or cell size may have: beyond them the
        planners' distances and OMPL's segment lengths underflow to 0 or overflow to infinity. */
    constexpr double kMinLength = 1e-6;
    constexpr double kMaxCoordinate = 1e7;

    /** \brief Throws InputError(file, field, ...) when `cost` (a count, computed in double so that it cannot wrap)
        exceeds `limit`: "<what> = <cost>, more than the limit of <limit> (raise it with limits: {<key>: N} in the
        scenario)". `what` describes the product, e.g. "height x width = 100000 x 100000 cells". */
    void requireWithinLimit(const std::string &file, const std::string &field, const std::string &what, double cost,
                            double limit, const std::string &key);

    /** \brief "1e+10" style text of a large count; "1200" for a small one. */
    std::string formatCount(double count);
}  // namespace bgonav
