#pragma once

#include <fstream>
#include <string>

#include <gtest/gtest.h>

// Writes a scenario file into the test's temporary folder and returns its path.
inline std::string writeScenario(const std::string &name, const std::string &text)
{
    const std::string path = ::testing::TempDir() + "bgonav_harness_" + name + ".yaml";
    std::ofstream(path) << text;
    return path;
}
