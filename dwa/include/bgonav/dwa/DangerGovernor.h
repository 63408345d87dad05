#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "bgonav/dwa/Config.h"
#include "bgonav/dwa/Types.h"

namespace bgonav::dwa
{
    struct DangerAssessment
    {
        DangerZone zone{DangerZone::Safe};
        double distance{std::numeric_limits<double>::infinity()};  ///< to the nearest mover, surface to surface
        std::size_t nearest{0};  ///< index of the nearest mover (valid when distance is finite)
        /** \brief The nearest mover is closing in: its distance to the UAV, both moving on (the UAV at its
            current velocity), shrinks over the next control period. */
        bool closing{false};
    };

    /** \brief The dual danger ranges (thesis 4.3.2), applied outside the critics like Nav2's collision
        monitor. d is the surface-to-surface distance from the UAV disc to a mover box at the current time.
        d > r1: Safe; r2 < d <= r1: Controllable (the window's v is capped at half the maximum speed, or at
        the window's lowest v when that is not reachable: the "halve the current speed" of docs/thesis.md, decision 5, applied at every
        step, compounds to a stop, and a UAV that enters the zone at rest could never start again); d <= r2: Extreme (the window's v collapses to 0
        target, the command brakes at brake_decel). Disabled (always Safe) when danger_ranges is false. */
    class DangerGovernor
    {
    public:
        explicit DangerGovernor(const Config &config) : config_(config) {}

        DangerAssessment assess(const UavState &state, const std::vector<PerceivedObstacle> &movers) const;

        /** \brief The window after the zone's speed cap. */
        VelocityWindow limitWindow(const VelocityWindow &window, DangerZone zone) const;

    private:
        Config config_;
    };
}  // namespace bgonav::dwa
