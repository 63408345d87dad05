# A 3D public benchmark map: Moving AI's voxel map "Complex" (a level of the game Warframe; Brewer &
# Sturtevant, "Benchmarks for Pathfinding in 3D Voxel Space", SoCS 2018; data under the Open Data Commons
# Attribution License, see data/3d/README.md). 246 x 154 x 205 voxels of 1 m, 46 298 blocked,
# merged into 5 075 boxes. Start and goal are the first problem of Complex.3dmap.3dscen, voxel (94, 89, 126)
# to voxel (160, 59, 94), at the voxel centres; its 26-connected optimum without corner cutting is
# 94.58554144 voxels, which `astar` at resolution 1 reproduces. The radius is the benchmark's point agent
# (1 mm, so that touching a blocked voxel counts as a collision, as the benchmark's no-corner-cutting rule).
map: {warframe: ../data/3d/movingai_warframe/Complex.3dmap, cell_size: 1.0}
start: [94.5, 89.5, 126.5]
goal: [160.5, 59.5, 94.5]
inflation: 0
uav:
  radius: 0.001
planner:
  name: bgo-rrt-connect
