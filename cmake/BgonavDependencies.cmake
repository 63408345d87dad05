# Finds bgo-nav's dependencies. Included both by the build and by the installed package
# config, so a consumer of find_package(bgonav) gets exactly the same targets.
include(CMakeFindDependencyMacro)

find_dependency(Eigen3 REQUIRED NO_MODULE)
find_dependency(fcl REQUIRED)
find_dependency(ompl REQUIRED)
# Static libraries carry their private link dependencies, so a consumer needs these targets too.
find_dependency(yaml-cpp REQUIRED)
find_dependency(octomap REQUIRED)
find_dependency(nlohmann_json REQUIRED)
find_dependency(CLI11 REQUIRED)

# OMPL 1.5.2 exports only variables; wrap them in a target that can be linked by name.
if(NOT TARGET bgonav_deps::ompl)
  add_library(bgonav_deps::ompl INTERFACE IMPORTED)
  set_target_properties(bgonav_deps::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
