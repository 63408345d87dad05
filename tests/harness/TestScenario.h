#pragma once

#include <fstream>
#include <string>

#include <gtest/gtest.h>

// A 20 m x 20 m world with one box, start and goal, and the UAV's limits: the base that tests add sections to.
inline const std::string kSmallSimScenario = R"(
bounds: [0, 0, 20, 20]
start: [1, 1]
goal: [18, 18]
boxes: [[8, 8, 9, 9]]
inflation: 0.1
uav: {radius: 0.3, max_speed: 1.5, max_yaw_rate: 0.5, max_accel: 0.4, max_yaw_accel: 1.0}
)";

// Writes a scenario file into the test's temporary folder and returns its path.
inline std::string writeScenario(const std::string &name, const std::string &text)
{
    const std::string path = ::testing::TempDir() + "bgonav_harness_" + name + ".yaml";
    std::ofstream(path) << text;
    return path;
}
