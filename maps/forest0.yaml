# A 3D public benchmark map: ETH Zurich ASL's Poisson forest 0 (ethz-asl/forest_gen, BSD 2-Clause; Oleynikova
# et al., "Continuous-Time Trajectory Optimization for Online UAV Replanning", IROS 2016), an OctoMap of
# 10 m x 10 m x 5 m at 0.1 m, 0.2 trees per m^2: 89 640 occupied voxels, merged into 14 740 boxes. Free and
# unknown space are both free. Start and goal are trial 0 of start_and_end.csv (map 0), 1 m above ground.
# The paper checks paths with a 1.0 x 1.0 x 0.8 m box; the sphere here (0.4 m + one 0.1 m voxel of
# inflation) fits in the 1.2 x 1.2 x 1.0 m box that the data's README guarantees free at every start and goal.
map: {octomap: ../data/3d/forest_gen/forest0.bt}
start: [-1.723340, -4.168233, 1.0]
goal: [3.230813, 0.271203, 1.0]
uav:
  radius: 0.4
planner:
  name: bgo-rrt-connect
