#pragma once

#include "bgonav/world/Scenario.h"
#include "bgonav/world/YamlFields.h"

namespace bgonav
{
    /** \brief loadScenario(file) on a file already parsed with loadYamlFile: the world validates its own keys and
        leaves the other sections (`planner`, `local`, `sensor`, `sim`, `dynamic_obstacles`) in `root` for the layer
        that owns them, which reads them through the same YamlFields, without a second parse. */
    Scenario loadScenario(const YamlFields &root);
}  // namespace bgonav
