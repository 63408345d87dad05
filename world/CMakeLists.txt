# bgonav::world — static obstacles as FCL objects, map and scenario loaders (2D grids, 3D voxel maps), clearance queries.
bgonav_add_library(world PUBLIC_DEPS Eigen3::Eigen fcl PRIVATE_DEPS yaml-cpp octomap)
