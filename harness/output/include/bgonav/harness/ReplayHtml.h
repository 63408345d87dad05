#pragma once

#include <string>
#include <vector>

#include "bgonav/harness/Metrics.h"
#include "bgonav/harness/MovingObstacle.h"
#include "bgonav/harness/PlanRunner.h"
#include "bgonav/world/Scenario.h"

namespace bgonav::harness
{
    /** \brief Danger ranges drawn around the UAV in a replay (dwa::Config r1, r2; enabled = danger_ranges). */
    struct ReplayDangerRanges
    {
        bool enabled{false};
        double r1{0.0};
        double r2{0.0};
    };

    /** \brief One self-contained HTML page (scripts and data inline, canvas drawing, no network) replaying the
        runs of `bgonav sim` or showing those of `bgonav plan`: the map, global paths, key points, trees, and for
        simulated runs the flight with a time slider, play/pause, the movers' boxes, the danger ranges, the
        sub-goal and plots of speed, yaw rate and clearance. Several runs go into one page, chosen from a list.

        Numbers are written with 2 decimals (3 for times and headings), which keeps a 60 s run at 10 Hz in tens of
        kilobytes. The page reads `#t=12.3&run=2` from its address and exposes `window.bgonavReplay` (seek,
        selectRun, state) for tests; see tests/browser. */
    class ReplayPage
    {
    public:
        ReplayPage(const Scenario &scenario, std::string title);

        /** \brief A simulated run; movers are the run's moving obstacles (for their sizes; centres come from
            run.obstacleTracks). */
        void addSimRun(const RunResult &run, const std::vector<MovingObstacle> &movers, double dt,
                       const ReplayDangerRanges &danger, const std::string &label);

        /** \brief A planning run; treeNote says why the tree is missing when result.tree is empty. */
        void addPlanRun(const PlanResult &result, const std::string &label, const std::string &treeNote);

        std::string html() const;
        void write(const std::string &file) const;

    private:
        std::string scenarioJson_;
        std::string title_;
        std::vector<std::string> runsJson_;
    };

    /** \brief The replay page's script and layout (ReplayPageScript.cpp): the HTML around the data, which is
        inserted where the template holds the placeholder kReplayDataMarker. */
    extern const char *const kReplayPageTemplate;
    extern const char *const kReplayDataMarker;
}  // namespace bgonav::harness
