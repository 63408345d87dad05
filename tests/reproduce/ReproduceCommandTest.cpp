// `bgonav reproduce` end to end: a --quick run in a scratch folder writes results.md with the thesis's six
// tables (row names, published reference numbers), results.json consistent with it, six well-formed SVG
// figures, drawn paths that are collision-free under an exact check written here; bad options fail early.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bgonav/world/Scenario.h"

namespace fs = std::filesystem;

namespace
{
    std::string readText(const fs::path &file)
    {
        std::ifstream in(file);
        std::stringstream buffer;
        buffer << in.rdbuf();
        return buffer.str();
    }

    struct ToolRun
    {
        int exitCode{-1};
        std::string out, err;
    };

    ToolRun runTool(const fs::path &dir, const std::string &args)
    {
        const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
        const std::string command = "cd '" + dir.string() + "' && timeout 300 '" + std::string(BGONAV_CLI) + "' " +
                                    args + " >'" + out + "' 2>'" + err + "'";
        const int status = std::system(command.c_str());
        ToolRun run;
        run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        run.out = readText(out);
        run.err = readText(err);
        return run;
    }

    fs::path scratch(const std::string &name)
    {
        const fs::path dir = fs::temp_directory_path() / ("bgonav_reproduce_" + std::to_string(::getpid()) + "_" + name);
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    const std::string mapsDir = std::string(BGONAV_SOURCE_DIR) + "/maps";

    const std::map<std::string, std::vector<std::string>> thesisRows = {
        {"T1", {"A*", "RRT", "ACO", "BGO-RRT"}},
        {"T2", {"A*", "RRT", "ACO", "BGO-RRT"}},
        {"T3", {"RRT", "RRT-Connect", "BGO-RRT", "BGO-RRT-Connect"}},
        {"T4", {"DWA", "EA-DWA"}},
        {"T5", {"BGO-RRT-Connect + DWA", "APF-RRT + APF (ref. [57])", "A* + DWA (ref. [58])", "BGO-RRT-Connect + EA-DWA"}},
        {"T6", {"BGO-RRT-Connect + DWA", "APF-RRT + APF (ref. [57])", "A* + DWA (ref. [58])", "BGO-RRT-Connect + EA-DWA"}}};

    /** The section of results.md from "## <id>:" to the next "## ". */
    std::string section(const std::string &md, const std::string &id)
    {
        const auto begin = md.find("\n## " + id + ":");
        if (begin == std::string::npos)
            return "";
        const auto end = md.find("\n## ", begin + 1);
        return md.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    }

    /** First cells of the first markdown table of a section (bold markers removed). */
    std::vector<std::string> firstTableRows(const std::string &text)
    {
        std::vector<std::string> rows;
        std::stringstream in(text);
        std::string line;
        bool inTable = false, pastRule = false;
        while (std::getline(in, line))
        {
            if (line.rfind("|", 0) != 0)
            {
                if (inTable)
                    break;
                continue;
            }
            inTable = true;
            if (line.rfind("|---", 0) == 0)
            {
                pastRule = true;
                continue;
            }
            if (!pastRule)
                continue;
            std::string cell = line.substr(2, line.find(" |", 1) - 2);
            cell.erase(std::remove(cell.begin(), cell.end(), '*'), cell.end());
            // "A*" loses its star to the bold filter; the bold markers are "**" pairs around the proposed row.
            rows.push_back(cell);
        }
        return rows;
    }

    std::string withoutStars(std::string s)
    {
        s.erase(std::remove(s.begin(), s.end(), '*'), s.end());
        return s;
    }

    /** Minimal XML well-formedness: every tag closed in order, attributes quoted, one root <svg>. */
    ::testing::AssertionResult wellFormedSvg(const std::string &text)
    {
        std::vector<std::string> stack;
        std::size_t pos = 0;
        int roots = 0;
        while ((pos = text.find('<', pos)) != std::string::npos)
        {
            const auto end = text.find('>', pos);
            if (end == std::string::npos)
                return ::testing::AssertionFailure() << "unterminated tag at " << pos;
            std::string tag = text.substr(pos + 1, end - pos - 1);
            pos = end + 1;
            if (std::count(tag.begin(), tag.end(), '"') % 2 != 0)
                return ::testing::AssertionFailure() << "unbalanced quotes in <" << tag << ">";
            if (tag.empty() || tag[0] == '?' || tag[0] == '!')
                continue;
            if (tag[0] == '/')
            {
                if (stack.empty() || stack.back() != tag.substr(1))
                    return ::testing::AssertionFailure() << "unexpected </" << tag.substr(1) << ">";
                stack.pop_back();
                continue;
            }
            const std::string name = tag.substr(0, tag.find_first_of(" \n/"));
            if (stack.empty())
                ++roots;
            if (tag.back() != '/')
                stack.push_back(name);
        }
        if (!stack.empty())
            return ::testing::AssertionFailure() << "unclosed <" << stack.back() << ">";
        if (roots != 1 || text.find("<svg") == std::string::npos)
            return ::testing::AssertionFailure() << roots << " root elements";
        return ::testing::AssertionSuccess();
    }

    double pointRect(double px, double py, const bgonav::Box &b)
    {
        const double dx = std::max({b.min.x() - px, 0.0, px - b.max.x()});
        const double dy = std::max({b.min.y() - py, 0.0, py - b.max.y()});
        return std::hypot(dx, dy);
    }

    double pointSegment(double px, double py, double ax, double ay, double bx, double by)
    {
        const double vx = bx - ax, vy = by - ay, l2 = vx * vx + vy * vy;
        const double t = l2 == 0.0 ? 0.0 : std::clamp(((px - ax) * vx + (py - ay) * vy) / l2, 0.0, 1.0);
        return std::hypot(ax + t * vx - px, ay + t * vy - py);
    }

    /** Exact planar segment-rectangle distance: 0 if they meet (Liang-Barsky), else the least of the end
        points to the rectangle and the corners to the segment. */
    double segmentRect(double ax, double ay, double bx, double by, const bgonav::Box &b)
    {
        double t0 = 0.0, t1 = 1.0;
        const double p[4] = {-(bx - ax), bx - ax, -(by - ay), by - ay};
        const double q[4] = {ax - b.min.x(), b.max.x() - ax, ay - b.min.y(), b.max.y() - ay};
        bool meets = true;
        for (int i = 0; i < 4 && meets; ++i)
        {
            if (p[i] == 0.0)
                meets = q[i] >= 0.0;
            else if (p[i] < 0.0)
                t0 = std::max(t0, q[i] / p[i]);
            else
                t1 = std::min(t1, q[i] / p[i]);
            meets = meets && t0 <= t1;
        }
        if (meets)
            return 0.0;
        double d = std::min(pointRect(ax, ay, b), pointRect(bx, by, b));
        for (double cx : {b.min.x(), b.max.x()})
            for (double cy : {b.min.y(), b.max.y()})
                d = std::min(d, pointSegment(cx, cy, ax, ay, bx, by));
        return d;
    }

    class QuickReproduce : public ::testing::Test
    {
    protected:
        static void SetUpTestSuite()
        {
            dir_ = new fs::path(scratch("quick"));
            run_ = new ToolRun(runTool(*dir_, "reproduce --quick --out out --maps '" + mapsDir + "'"));
        }
        static void TearDownTestSuite()
        {
            std::error_code ignored;
            fs::remove_all(*dir_, ignored);
            delete dir_;
            delete run_;
        }
        static fs::path out() { return *dir_ / "out"; }
        static fs::path *dir_;
        static ToolRun *run_;
    };
    fs::path *QuickReproduce::dir_ = nullptr;
    ToolRun *QuickReproduce::run_ = nullptr;
}  // namespace

TEST_F(QuickReproduce, ExitsZeroAndWritesSixTablesWithTheThesisRows)
{
    ASSERT_EQ(run_->exitCode, 0) << run_->err;
    const std::string md = readText(out() / "results.md");
    ASSERT_FALSE(md.empty());
    EXPECT_NE(md.find("Command: `bgonav reproduce"), std::string::npos);
    EXPECT_NE(md.find("--quick"), std::string::npos);
    EXPECT_NE(md.find("Date: "), std::string::npos);
    EXPECT_NE(md.find("Machine: "), std::string::npos);
    for (const auto &[id, rows] : thesisRows)
    {
        const std::string text = section(md, id);
        ASSERT_FALSE(text.empty()) << id;
        std::vector<std::string> expected;
        for (const auto &r : rows)
            expected.push_back(withoutStars(r));
        EXPECT_EQ(firstTableRows(text), expected) << id;
        EXPECT_NE(text.find("3 runs per algorithm"), std::string::npos) << id;
        EXPECT_NE(text.find("Where ours differs from the thesis"), std::string::npos) << id;
    }
}

TEST_F(QuickReproduce, EndsWithTheBenchmarkFragmentSectionsMissingInAFreshFolder)
{
    ASSERT_EQ(run_->exitCode, 0) << run_->err;
    const std::string md = readText(out() / "results.md");
    const auto t6 = md.find("\n## T6:");
    ASSERT_NE(t6, std::string::npos);
    for (const std::string file : {"public_maps.md", "scaling.md", "anytime.md"})
    {
        const auto line = md.find("`" + file + "` is missing: run `");
        EXPECT_NE(line, std::string::npos) << file;
        EXPECT_GT(line, t6) << file;
    }
}

TEST_F(QuickReproduce, PrintsTheThesisNumbersAndRatiosBesideOurs)
{
    ASSERT_EQ(run_->exitCode, 0) << run_->err;
    const std::string md = readText(out() / "results.md");
    EXPECT_NE(section(md, "T1").find("| A* | 3776 |"), std::string::npos);
    EXPECT_NE(section(md, "T1").find("34.51"), std::string::npos);
    EXPECT_NE(section(md, "T2").find("| **BGO-RRT** | 654 |"), std::string::npos);
    const std::string t3 = section(md, "T3");
    EXPECT_NE(t3.find("| **BGO-RRT-Connect** | 125 |"), std::string::npos);
    EXPECT_NE(t3.find("-84.3%"), std::string::npos);  // the thesis's node ratio to RRT, recomputed
    EXPECT_NE(t3.find("-85.3%"), std::string::npos);  // its time ratio to RRT
    EXPECT_NE(section(md, "T4").find("| DWA | 14.55 |"), std::string::npos);
    EXPECT_NE(section(md, "T4").find("-28.4%"), std::string::npos);
    EXPECT_NE(section(md, "T5").find("172.7"), std::string::npos);
    EXPECT_NE(section(md, "T6").find("-9.4%"), std::string::npos);
    for (const char *id : {"T5", "T6"})
        EXPECT_NE(section(md, id).find("| key-point route's own turning: ours (deg) |"), std::string::npos) << id;
}

TEST_F(QuickReproduce, JsonAgreesWithTheRunCounts)
{
    ASSERT_EQ(run_->exitCode, 0) << run_->err;
    const nlohmann::json doc = nlohmann::json::parse(readText(out() / "results.json"));
    ASSERT_EQ(doc["tables"].size(), 6u);
    for (const auto &table : doc["tables"])
    {
        const std::string id = table["id"];
        EXPECT_EQ(table["runs"], 3) << id;
        ASSERT_EQ(table["rows"].size(), thesisRows.at(id).size()) << id;
        for (std::size_t i = 0; i < table["rows"].size(); ++i)
        {
            const auto &row = table["rows"][i];
            EXPECT_EQ(row["algorithm"], thesisRows.at(id)[i]);
            const int failures = row["counts"]["failures"];
            EXPECT_GE(failures, 0);
            EXPECT_LE(failures, 3);
            // Statistics are over the successful runs: successes + failures = runs.
            EXPECT_EQ(int(row["stats"]["length"]["n"]) + failures, 3) << id << " " << row["algorithm"];
            EXPECT_FALSE(row["thesis"].empty()) << id;
            if (id == "T5" || id == "T6")
            {
                // The key-point route's own turning, over the same successful runs; the straight line from start
                // to goal is blocked on this map, so every route turns.
                EXPECT_EQ(row["stats"]["route_turn"]["n"], row["stats"]["length"]["n"]) << id;
                if (int(row["stats"]["length"]["n"]) > 0)
                {
                    EXPECT_GT(double(row["stats"]["route_turn"]["mean"]), 10.0) << id << " " << row["algorithm"];
                }
            }
        }
    }
}

TEST_F(QuickReproduce, DrawnPlannedPathsAreCollisionFreeAndJoinStartToGoal)
{
    ASSERT_EQ(run_->exitCode, 0) << run_->err;
    const nlohmann::json doc = nlohmann::json::parse(readText(out() / "results.json"));
    int checked = 0;
    for (const auto &table : doc["tables"])
    {
        if (table["id"] != "T1" && table["id"] != "T2" && table["id"] != "T3")
            continue;
        const bgonav::Scenario scenario = bgonav::loadScenario(mapsDir + "/" + std::string(table["scenario"]));
        const double radius = scenario.planningRadius();
        for (const auto &row : table["rows"])
        {
            if (!row["drawn_run"]["available"])
                continue;
            const auto &path = row["drawn_run"]["path"];
            ASSERT_GE(path.size(), 2u);
            EXPECT_NEAR(double(path.front()[0]), scenario.start.x(), 1e-6);
            EXPECT_NEAR(double(path.front()[1]), scenario.start.y(), 1e-6);
            EXPECT_NEAR(double(path.back()[0]), scenario.goal.x(), 1e-6);
            EXPECT_NEAR(double(path.back()[1]), scenario.goal.y(), 1e-6);
            for (std::size_t i = 1; i < path.size(); ++i)
                for (const auto &box : scenario.boxes)
                    ASSERT_GT(segmentRect(path[i - 1][0], path[i - 1][1], path[i][0], path[i][1], box), radius - 1e-9)
                        << table["id"] << " " << row["algorithm"] << " segment " << i;
            ++checked;
        }
    }
    EXPECT_GE(checked, 9);  // at least the RRT-family rows of T1-T3 always find a path here
}

TEST_F(QuickReproduce, WritesSixWellFormedFiguresLinkedFromResults)
{
    ASSERT_EQ(run_->exitCode, 0) << run_->err;
    const std::string md = readText(out() / "results.md");
    const nlohmann::json doc = nlohmann::json::parse(readText(out() / "results.json"));
    for (const auto &table : doc["tables"])
    {
        const std::string figure = table["figure"];
        EXPECT_NE(md.find("](" + figure + ")"), std::string::npos) << figure;
        const std::string svg = readText(out() / figure);
        ASSERT_FALSE(svg.empty()) << figure;
        EXPECT_TRUE(wellFormedSvg(svg)) << figure;
        // One legend entry per algorithm, named as in the table.
        for (const auto &row : table["rows"])
        {
            std::string name = row["algorithm"];
            EXPECT_NE(svg.find(">" + name), std::string::npos) << figure << " lacks " << name;
        }
        int drawn = 0;
        for (const auto &row : table["rows"])
            drawn += row["drawn_run"]["available"] ? 1 : 0;
        std::size_t polylines = 0, pos = 0;
        while ((pos = svg.find("<polyline", pos)) != std::string::npos)
            ++polylines, ++pos;
        EXPECT_GE(polylines, std::size_t(drawn + int(table["rows"].size())));  // paths + legend swatches
    }
}

TEST(ReproduceErrors, ZeroRunsIsAnErrorNamingTheOption)
{
    const fs::path dir = scratch("zero");
    for (const std::string option : {"--runs-static", "--runs-dynamic"})
    {
        const ToolRun run = runTool(dir, "reproduce " + option + " 0 --out out --maps '" + mapsDir + "'");
        EXPECT_EQ(run.exitCode, 1) << option;
        EXPECT_NE(run.err.find(option), std::string::npos) << run.err;
        EXPECT_FALSE(fs::exists(dir / "out" / "results.md"));
        EXPECT_EQ(run.out.find("T1"), std::string::npos) << "no experiment may run: " << run.out;
    }
    fs::remove_all(dir);
}

TEST(ReproduceErrors, UnwritableOutIsAnErrorBeforeAnyWork)
{
    const fs::path dir = scratch("unwritable");
    std::ofstream(dir / "a_file") << "not a folder";
    const ToolRun run = runTool(dir, "reproduce --quick --out a_file/results --maps '" + mapsDir + "'");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.err.find("--out"), std::string::npos) << run.err;
    EXPECT_EQ(run.out.find("T1"), std::string::npos) << "no experiment may run: " << run.out;
    fs::remove_all(dir);
}

TEST(ReproduceErrors, OtherBadOptions)
{
    const fs::path dir = scratch("bad");
    ToolRun run = runTool(dir, "reproduce --quick --out out --maps no_such_maps");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.err.find("--maps"), std::string::npos) << run.err;
    run = runTool(dir, "reproduce --quick --out out --seed 0 --maps '" + mapsDir + "'");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.err.find("--seed"), std::string::npos) << run.err;
    run = runTool(dir, "reproduce --quick --out out --time-limit 0 --maps '" + mapsDir + "'");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.err.find("--time-limit"), std::string::npos) << run.err;
    run = runTool(dir, "reproduce --quick --runs-static 5 --out out --maps '" + mapsDir + "'");
    EXPECT_EQ(run.exitCode, 2) << "--quick and --runs-static exclude each other";
    EXPECT_FALSE(fs::exists(dir / "out" / "results.md"));
    fs::remove_all(dir);
}
