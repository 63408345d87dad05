# bgonav::dwa — local controllers (DWA, EA-DWA, APF) and key-point extraction. Knows points and a
# world, not OMPL.
bgonav_add_library(dwa PUBLIC_DEPS bgonav::world)
