// `--html` of sim and plan: one self-contained page holding every run (tests/browser opens it in Chromium).
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "support/ToolProcess.h"

namespace
{
    using tool_test::readText;
    using tool_test::runTool;
    using tool_test::ScratchDir;
    using tool_test::sourceFile;

    std::size_t count(const std::string &text, const std::string &what)
    {
        std::size_t n = 0;
        for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
            ++n;
        return n;
    }

    TEST(ReplayPage, SimPageHoldsEveryRunInlineWithoutNetwork)
    {
        ScratchDir dir;
        const auto run = runTool(dir, "sim '" + sourceFile("maps/t6_fusion_dynamic.yaml") +
                                          "' --runs 2 --quiet --html run.html");
        ASSERT_EQ(run.exitCode, 0) << run.err;
        const std::string page = readText(dir.file("run.html"));
        EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
        EXPECT_EQ(count(page, "\"kind\":\"sim\""), 2u);
        EXPECT_EQ(count(page, "\"movers\":[{\"w\":5,\"h\":5"), 2u) << "both runs carry the two 5 x 5 m movers";
        EXPECT_NE(page.find("\"r1\":5,\"r2\":2"), std::string::npos) << "the scenario's danger ranges";
        EXPECT_FALSE(std::regex_search(page, std::regex("https?://|<script[^>]+src=|<link")));
        EXPECT_EQ(page.find("/*BGONAV_REPLAY_DATA*/"), std::string::npos) << "the data replaced the marker";
    }

    TEST(ReplayPage, PlanPageKeepsTheTreesOfTheFirstRunsAndSaysSoForTheOthers)
    {
        ScratchDir dir;
        const auto run = runTool(dir, "plan '" + sourceFile("maps/t3_bidirectional.yaml") +
                                          "' -p rrt-connect --runs 11 --quiet --html plan.html");
        ASSERT_EQ(run.exitCode, 0) << run.err;
        const std::string page = readText(dir.file("plan.html"));
        EXPECT_EQ(count(page, "\"kind\":\"plan\""), 11u);
        const std::regex withTree("\"tree\":\\[[0-9]");
        EXPECT_EQ(std::distance(std::sregex_iterator(page.begin(), page.end(), withTree), std::sregex_iterator()),
                  10);
        EXPECT_EQ(count(page, "\"tree\":[],\"treeNote\":\"only the first 10 runs keep their tree\""), 1u);
    }

    TEST(ReplayPage, UnwritablePageIsAnErrorNamingTheFile)
    {
        ScratchDir dir;
        const auto run = runTool(dir, "sim '" + sourceFile("maps/t6_fusion_dynamic.yaml") +
                                          "' --quiet --html no/such/dir/run.html");
        EXPECT_EQ(run.exitCode, 1);
        EXPECT_NE(run.err.find("no/such/dir/run.html"), std::string::npos) << run.err;
        EXPECT_NE(run.err.find("--html"), std::string::npos) << run.err;
    }
}  // namespace
