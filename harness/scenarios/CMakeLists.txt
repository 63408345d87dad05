# bgonav::scenarios: generated scenario families (`bgonav generate`) and the feasibility oracle that labels them
# (`bgonav oracle`): layouts a controller benchmark can be run on by the hundred, each known solvable or not.
bgonav_add_library(scenarios PUBLIC_DEPS bgonav::sim)
