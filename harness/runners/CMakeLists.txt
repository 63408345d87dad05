# bgonav::runners: planning runs (OMPL planners on a scenario), simulation runs (global plan + controller)
# and the benchmark experiments built from them.
bgonav_add_library(runners PUBLIC_DEPS bgonav::sim bgonav::ompl_plugins PRIVATE_DEPS yaml-cpp)
