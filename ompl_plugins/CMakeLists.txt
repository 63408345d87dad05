# bgonav::ompl_plugins — OMPL planners (BGO-RRT, BGO-RRT-Connect, baselines), path post-processing,
# and the OMPL validity checker / motion validator over a bgonav::World.
bgonav_add_library(ompl_plugins PUBLIC_DEPS bgonav::world bgonav_deps::ompl)
