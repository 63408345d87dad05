// SvgPlot, the one chart writer of bench, reproduce and the benchmark programs, and `bgonav bench --svg`.
#include <cmath>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bgonav/harness/SvgPlot.h"
#include "support/ToolProcess.h"

namespace
{
    using tool_test::readText;
    using tool_test::runTool;
    using tool_test::ScratchDir;
    using tool_test::sourceFile;

    std::vector<std::string> matches(const std::string &text, const std::string &pattern)
    {
        std::vector<std::string> out;
        const std::regex re(pattern);
        for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
            out.push_back((*it)[1].str());
        return out;
    }

    TEST(SvgPlot, BoxStatsAreMatplotlibs)
    {
        // numpy's linear quantiles of 1..10: 3.25, 5.5, 7.75; IQR 4.5, so 100 lies beyond 7.75 + 6.75
        std::vector<double> values{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
        bgonav::BoxStats b = bgonav::boxStats(values);
        EXPECT_DOUBLE_EQ(b.q1, 3.25);
        EXPECT_DOUBLE_EQ(b.median, 5.5);
        EXPECT_DOUBLE_EQ(b.q3, 7.75);
        EXPECT_DOUBLE_EQ(b.whiskerLow, 1.0);
        EXPECT_DOUBLE_EQ(b.whiskerHigh, 10.0);
        EXPECT_TRUE(b.outliers.empty());

        values.push_back(100.0);
        values.push_back(std::numeric_limits<double>::infinity());  // left out
        b = bgonav::boxStats(values);
        EXPECT_EQ(b.n, 11u);
        EXPECT_DOUBLE_EQ(b.median, 6.0);
        EXPECT_DOUBLE_EQ(b.whiskerHigh, 10.0);
        ASSERT_EQ(b.outliers.size(), 1u);
        EXPECT_DOUBLE_EQ(b.outliers.front(), 100.0);
    }

    TEST(SvgPlot, OneBoxPerCategoryPlacedByItsValues)
    {
        bgonav::SvgPlot plot("t", "s");
        plot.addBox("low", {1, 2, 3});
        plot.addBox("high", {7, 8, 9});
        plot.addBox("none", {});
        const std::string svg = plot.svg();
        EXPECT_EQ(matches(svg, "<g class=\"box\" data-n=\"(\\d+)\"").size(), 2u);
        EXPECT_NE(svg.find("no data"), std::string::npos);
        // the median lines (red, 2 px): a larger value is drawn higher, i.e. at a smaller y
        const auto medians = matches(svg, "y1=\"([0-9.]+)\" y2=\"[0-9.]+\" stroke=\"#d62728\"");
        ASSERT_EQ(medians.size(), 2u);
        EXPECT_GT(std::stod(medians[0]), std::stod(medians[1]));
        EXPECT_THROW(plot.addBar("x", 1.0), std::logic_error);
    }

    TEST(SvgPlot, BarsAndLinesWithRoundTicks)
    {
        bgonav::SvgPlot bars("solved", "%");
        bars.setYRange(0.0, 100.0);
        bars.addBar("a", 50.0, "5/10");
        bars.addBar("b", 100.0, "10/10");
        const std::string svg = bars.svg();
        const auto heights = matches(svg, "class=\"bar\" data-value=\"[0-9.]+\" x=\"[0-9.]+\" y=\"[0-9.]+\" "
                                          "width=\"[0-9.]+\" height=\"([0-9.]+)\"");
        ASSERT_EQ(heights.size(), 2u);
        EXPECT_NEAR(2.0 * std::stod(heights[0]), std::stod(heights[1]), 0.2);
        EXPECT_NE(svg.find(">5/10<"), std::string::npos);
        for (const char *tick : {">0<", ">20<", ">40<", ">60<", ">80<", ">100<"})
            EXPECT_NE(svg.find(tick), std::string::npos) << tick;

        bgonav::SvgPlot lines("within 5 %", "fraction");
        lines.setLogX(true);
        lines.addLine("p", {{0.1, 0.0}, {1.0, 0.5}, {1000.0, 1.0}});
        const std::string l = lines.svg();
        EXPECT_EQ(matches(l, "<polyline class=\"line\"[^>]*points=\"([^\"]*)\"").size(), 1u);
        for (const char *tick : {">0.1<", ">1<", ">10<", ">100<", ">1000<"})
            EXPECT_NE(l.find(tick), std::string::npos) << tick;
    }

    TEST(SvgPlot, BenchDrawsTimeLengthAndSolvedPerPlanner)
    {
        ScratchDir dir;
        const auto run = runTool(dir, "bench '" + sourceFile("maps/t3_bidirectional.yaml") +
                                          "' -p rrt-connect,bgo-rrt-connect -n 4 -t 1 --log b.log --svg b -q");
        ASSERT_EQ(run.exitCode, 0) << run.err;
        const std::string time = readText(dir.file("b_time.svg")), length = readText(dir.file("b_length.svg"));
        EXPECT_EQ(matches(time, "<g class=\"box\" data-n=\"(\\d+)\""), (std::vector<std::string>{"4", "4"}));
        EXPECT_NE(time.find(">geometric_bgo-rrt-connect<"), std::string::npos);
        EXPECT_EQ(matches(length, "<g class=\"box\" data-n=\"(\\d+)\"").size(), 2u);
        const std::string solved = readText(dir.file("b_solved.svg"));
        EXPECT_EQ(matches(solved, ">(\\d+/\\d+)<"), (std::vector<std::string>{"4/4", "4/4"}));
    }
}  // namespace
