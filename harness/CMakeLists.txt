# bgonav::harness: everything above the planners and the controller, in six layers, each its own folder
# and target (a layer links only the ones before it):
#   sim/          bgonav::sim          the closed-loop simulation: stepping, moving obstacles, sensor and camera,
#                                      swept collisions, metrics, the scenario's `sim` sections
#   scenarios/    bgonav::scenarios    generated scenario families and their feasibility oracle (`generate`, `oracle`)
#   runners/      bgonav::runners      planning runs, simulation runs and benchmark experiments on a scenario
#   output/       bgonav::output       what the tool and the experiments write: JSON results, SVG pictures,
#                                      the build's `git describe`
#   experiments/  bgonav::experiments  the thesis experiments T1-T6 that `bgonav reproduce` runs and reports
#   cli/          bgonav::commands     the subcommands of the `bgonav` tool, and the tool itself
# Each folder keeps its headers under include/bgonav/harness/, so a header is included as
# "bgonav/harness/X.h" whichever layer holds it. bgonav::harness links all six.
add_subdirectory(sim)
add_subdirectory(scenarios)
add_subdirectory(runners)
add_subdirectory(output)
add_subdirectory(experiments)
add_subdirectory(cli)

set(harness_layers bgonav::sim bgonav::scenarios bgonav::runners bgonav::output bgonav::experiments bgonav::commands)
foreach(layer ${harness_layers})
  if(NOT TARGET ${layer})
    message(STATUS "bgonav: module harness skipped, it needs ${layer}")
    return()
  endif()
endforeach()
add_library(bgonav_harness INTERFACE)
add_library(bgonav::harness ALIAS bgonav_harness)
set_target_properties(bgonav_harness PROPERTIES EXPORT_NAME harness)
target_link_libraries(bgonav_harness INTERFACE ${harness_layers})
install(TARGETS bgonav_harness EXPORT bgonavTargets)
