# bgonav::sim: the closed-loop simulation a program links to fly a local controller through a world with
# moving obstacles (no OMPL planning, no command line).
bgonav_add_library(sim PUBLIC_DEPS bgonav::dwa PRIVATE_DEPS yaml-cpp)
