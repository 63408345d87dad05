# bgonav::scenarios: generated scenario families (`bgonav generate`) and what is known of them: layouts that
# a controller benchmark can be run on by the hundred.
bgonav_add_library(scenarios PUBLIC_DEPS bgonav::sim)
