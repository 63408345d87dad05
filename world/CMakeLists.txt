# bgonav::world — static obstacles as FCL objects, map and scenario loaders, clearance queries.
bgonav_add_library(world PUBLIC_DEPS Eigen3::Eigen fcl PRIVATE_DEPS yaml-cpp)
