// Builds the data of a replay page as compact JSON text (numbers rounded, columns as arrays) and inserts it into
// the page template of ReplayPageScript.cpp.
#include "bgonav/harness/ReplayHtml.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "bgonav/harness/OutputFile.h"

namespace bgonav::harness
{
    namespace
    {
        /** `value` with at most `decimals` decimals and no trailing zeros; null for NaN and infinity. */
        std::string number(double value, int decimals = 2)
        {
            if (!std::isfinite(value))
                return "null";
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
            std::string text = buffer;
            if (text.find('.') != std::string::npos)
            {
                text.erase(text.find_last_not_of('0') + 1);
                if (text.back() == '.')
                    text.pop_back();
            }
            return text == "-0" ? "0" : text;
        }

        /** A JSON string; '<' is escaped too, so that no text can close the page's script element. */
        std::string quoted(const std::string &text)
        {
            std::string out = "\"";
            for (char c : text)
            {
                if (c == '"' || c == '\\')
                    out += std::string("\\") + c;
                else if (c == '<')
                    out += "\\u003c";
                else if (c == '\n')
                    out += "\\n";
                else if (static_cast<unsigned char>(c) < 0x20)
                    out += ' ';
                else
                    out += c;
            }
            return out + "\"";
        }

        template <class Range, class Get>
        std::string column(const Range &items, Get get, int decimals = 2)
        {
            std::string out = "[";
            bool first = true;
            for (const auto &item : items)
            {
                out += (first ? "" : ",") + number(get(item), decimals);
                first = false;
            }
            return out + "]";
        }

        std::string points(const std::vector<Eigen::Vector2d> &pts)
        {
            std::string out = "[";
            for (std::size_t i = 0; i < pts.size(); ++i)
                out += (i ? ",[" : "[") + number(pts[i].x()) + "," + number(pts[i].y()) + "]";
            return out + "]";
        }

        std::vector<Eigen::Vector2d> flat(const std::vector<Eigen::Vector3d> &pts)
        {
            std::vector<Eigen::Vector2d> out;
            for (const auto &p : pts)
                out.push_back(p.head<2>());
            return out;
        }

        std::string box(const Box &b)
        {
            return "[" + number(b.min.x()) + "," + number(b.min.y()) + "," + number(b.max.x()) + "," +
                   number(b.max.y()) + "]";
        }
    }  // namespace

    ReplayPage::ReplayPage(const Scenario &scenario, std::string title) : title_(std::move(title))
    {
        std::string boxes = "[";
        for (std::size_t i = 0; i < scenario.boxes.size(); ++i)
            boxes += (i ? "," : "") + box(scenario.boxes[i]);
        boxes += "]";
        scenarioJson_ = "\"file\":" + quoted(scenario.file) + ",\"bounds\":" + box(scenario.bounds) +
                        ",\"boxes\":" + boxes + ",\"start\":" + points({scenario.start.head<2>()}) +
                        ",\"goal\":" + points({scenario.goal.head<2>()}) + ",\"uavRadius\":" +
                        number(scenario.uavRadius) + ",\"planningRadius\":" + number(scenario.planningRadius());
    }

    void ReplayPage::addSimRun(const RunResult &run, const std::vector<MovingObstacle> &movers, double dt,
                               const ReplayDangerRanges &danger, const std::string &label)
    {
        const auto &tr = run.trajectory;
        std::string traj = "{\"t\":" + column(tr, [](const TrajectorySample &s) { return s.t; }, 3) +
                           ",\"x\":" + column(tr, [](const TrajectorySample &s) { return s.x; }) +
                           ",\"y\":" + column(tr, [](const TrajectorySample &s) { return s.y; }) +
                           ",\"h\":" + column(tr, [](const TrajectorySample &s) { return s.heading; }, 3) +
                           ",\"v\":" + column(tr, [](const TrajectorySample &s) { return s.v; }) +
                           ",\"w\":" + column(tr, [](const TrajectorySample &s) { return s.w; }) +
                           ",\"sx\":" + column(tr, [](const TrajectorySample &s) { return s.subGoalX; }) +
                           ",\"sy\":" + column(tr, [](const TrajectorySample &s) { return s.subGoalY; }) +
                           ",\"z\":" + column(tr, [](const TrajectorySample &s) { return double(s.zone); }, 0) +
                           ",\"c\":" + column(tr, [](const TrajectorySample &s) { return s.clearance; }) + "}";
        std::string moverJson = "[";
        for (std::size_t i = 0; i < run.obstacleTracks.size() && i < movers.size(); ++i)
        {
            const auto &track = run.obstacleTracks[i];
            moverJson += std::string(i ? "," : "") + "{\"w\":" + number(movers[i].size.x()) + ",\"h\":" +
                         number(movers[i].size.y()) + ",\"x\":" +
                         column(track, [](const Eigen::Vector2d &c) { return c.x(); }) + ",\"y\":" +
                         column(track, [](const Eigen::Vector2d &c) { return c.y(); }) + "}";
        }
        moverJson += "]";
        std::ostringstream out;
        out << "{\"kind\":\"sim\",\"label\":" << quoted(label) << ",\"seed\":" << run.seed
            << ",\"outcome\":" << quoted(run.outcome) << ",\"success\":" << (run.success ? "true" : "false")
            << ",\"collisions\":" << run.collisions << ",\"simTime\":" << number(run.simTime, 3)
            << ",\"length\":" << number(run.pathLength) << ",\"dt\":" << number(dt, 4)
            << ",\"danger\":" << (danger.enabled ? "true" : "false") << ",\"r1\":" << number(danger.r1)
            << ",\"r2\":" << number(danger.r2) << ",\"path\":" << points(run.globalPath)
            << ",\"keys\":" << points(run.keyPoints) << ",\"traj\":" << traj << ",\"movers\":" << moverJson << "}";
        runsJson_.push_back(out.str());
    }

    void ReplayPage::addPlanRun(const PlanResult &result, const std::string &label, const std::string &treeNote)
    {
        std::string tree = "[";
        for (std::size_t i = 0; i < result.tree.size(); ++i)
        {
            const TreeEdge &e = result.tree[i];
            tree += std::string(i ? "," : "") + number(e.from.x()) + "," + number(e.from.y()) + "," +
                    number(e.to.x()) + "," + number(e.to.y()) + "," + std::to_string(e.tag);
        }
        tree += "]";
        std::ostringstream out;
        out << "{\"kind\":\"plan\",\"label\":" << quoted(label) << ",\"seed\":" << result.seed
            << ",\"outcome\":" << quoted(result.solved ? "solved" : result.statusText)
            << ",\"success\":" << (result.solved ? "true" : "false") << ",\"time\":" << number(result.solveTime, 4)
            << ",\"length\":" << number(result.length) << ",\"vertices\":" << result.vertices
            << ",\"path\":" << points(flat(result.path)) << ",\"tree\":" << tree
            << ",\"treeNote\":" << quoted(result.tree.empty() ? treeNote : std::string()) << "}";
        runsJson_.push_back(out.str());
    }

    std::string ReplayPage::html() const
    {
        std::string data = "{\"title\":" + quoted(title_) + "," + scenarioJson_ + ",\"runs\":[";
        for (std::size_t i = 0; i < runsJson_.size(); ++i)
            data += (i ? ",\n" : "\n") + runsJson_[i];
        data += "]}";
        std::string page = kReplayPageTemplate;
        const std::string marker = kReplayDataMarker;
        page.replace(page.find(marker), marker.size(), data);
        return page;
    }

    void ReplayPage::write(const std::string &file) const { writeOutputFile(file, html(), "--html (HTML page)"); }
}  // namespace bgonav::harness
