#pragma once

// The simulation sections' entry point (FuzzInputs.h has the world's parsers); apart because it needs the harness.

#include "FuzzInputs.h"
#include "bgonav/harness/SimConfig.h"

namespace bgonav::fuzz
{
    /** \brief The simulation's sections (sim, sensor, dynamic_obstacles, local, uav): the fuzzer's bytes follow
        a valid 2D world, so that they reach the harness's reader. */
    inline int simSections(const std::uint8_t *data, std::size_t size)
    {
        const std::string world = "bounds: [0, 0, 20, 20]\nstart: [1, 1]\ngoal: [18, 18]\nboxes: [[8, 8, 9, 9]]\n" +
                                  fuzzLimits();
        const std::string file =
            writeScratch("sim.yaml", world + std::string(reinterpret_cast<const char *>(data), size));
        return refusedOnlyWithInputError([&] { harness::loadSimScenario(file); });
    }
}  // namespace bgonav::fuzz
