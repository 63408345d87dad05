#include "bgonav/ompl_plugins/PathPostProcessing.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "bgonav/ompl_plugins/ClearanceMargin.h"
#include "bgonav/ompl_plugins/PositionAccess.h"
#include "bgonav/ompl_plugins/WorldValidity.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** Fraction of tightening's resolution that a corner's remaining cut may be worth when its bisection stops
        (and below which a whole corner is not worth cutting): small enough that the many shallow corners of the
        later rounds add up to no longer a path than a bracket of the resolution along the shorter leg gave. */
    constexpr double kCutPrecision = 0.1;
    std::vector<Eigen::Vector3d> positionsOf(const og::PathGeometric &path, const bgonav::PositionAccess &access)
    {
        std::vector<Eigen::Vector3d> p;
        p.reserve(path.getStateCount());
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            p.push_back(access.get(path.getState(i)));
        return p;
    }


    /** Removes every interior vertex whose neighbours are joined by a valid straight motion that keeps the
        kinematic constraints (as greedyPrune tests them), scanning forward once: O(n) motion checks, against
        greedyPrune's O(n^2). Tightening leaves such vertices (a cut point that lines up with the next one). */
    void dropRedundantVertices(og::PathGeometric &path, const bgonav::KinematicConstraints &constraints,
                               const bgonav::PositionAccess &access, const bgonav::MarginMotionCheck &check,
                               const ob::PlannerTerminationCondition &ptc)
    {
        const ob::SpaceInformationPtr &si = path.getSpaceInformation();
        std::vector<ob::State *> &s = path.getStates();
        std::size_t i = 1;
        while (i + 1 < s.size() && !ptc)
        {
            bool allowed = true;
            if (constraints.any())
            {
                const Eigen::Vector3d a = access.get(s[i - 1]), b = access.get(s[i + 1]);
                allowed = constraints.segmentAllowed(a, b, i + 2 == s.size()) &&
                          (i < 2 || constraints.turnAllowed(access.get(s[i - 2]), a, b)) &&
                          (i + 2 >= s.size() || constraints.turnAllowed(a, b, access.get(s[i + 2])));
            }
            if (allowed && check(s[i - 1], s[i + 1]))
            {
                si->freeState(s[i]);
                s.erase(s.begin() + static_cast<std::ptrdiff_t>(i));
                // s[i] is now the old s[i + 1]: test it against its new predecessor
            }
            else
                ++i;
        }
    }
}  // namespace

bool bgonav::greedyPrune(og::PathGeometric &path, const KinematicConstraints &constraints,
                         const ob::PlannerTerminationCondition &ptc, double clearanceMargin)
{
    const std::size_t n = path.getStateCount();
    if (n < 3)
        return true;
    const ob::SpaceInformationPtr &si = path.getSpaceInformation();
    // Positions are needed only for the kinematic constraints, so pruning works on any space without them.
    std::vector<Eigen::Vector3d> p;
    if (constraints.any())
        p = positionsOf(path, PositionAccess(*si->getStateSpace()));
    std::vector<ob::State *> &s = path.getStates();
    const double inputLength = path.length();
    // Shortcuts keep the margin; the fallback, the input's own segment, is kept as it is.
    const MarginMotionCheck check(si, clearanceMargin);

    // Kept indices, collected from the goal backwards.
    std::vector<std::size_t> kept{n - 1};
    bool completed = true;
    std::size_t cur = n - 1;
    bool hasNext = false;
    std::size_t next = 0;
    while (cur > 0)
    {
        if (ptc)
        {
            for (std::size_t i = cur; i-- > 0;)
                kept.push_back(i);
            completed = false;
            break;
        }
        std::size_t chosen = cur - 1;
        for (std::size_t j = 0; j + 1 < cur; ++j)
        {
            if (constraints.any())
            {
                if (!constraints.segmentAllowed(p[j], p[cur], cur == n - 1))
                    continue;
                if (hasNext && !constraints.turnAllowed(p[j], p[cur], p[next]))
                    continue;
                if (j > 0 && !constraints.turnAllowed(p[j - 1], p[j], p[cur]))
                    continue;
            }
            if (check(s[j], s[cur]))
            {
                chosen = j;
                break;
            }
        }
        kept.push_back(chosen);
        next = cur;
        hasNext = true;
        cur = chosen;
    }
    std::reverse(kept.begin(), kept.end());
    if (kept.size() == n)
        return completed;

    std::vector<ob::State *> pruned;
    pruned.reserve(kept.size());
    std::vector<bool> keep(n, false);
    for (std::size_t i : kept)
        keep[i] = true;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (keep[i])
            pruned.push_back(s[i]);
        else
            si->freeState(s[i]);
    }
    s.swap(pruned);
    // A metric distance makes this impossible; the check documents and enforces the promise.
    if (path.length() > inputLength + 1e-9)
        OMPL_WARN("bgonav::greedyPrune: pruned path is longer than its input (%g > %g); non-metric distance?",
                  path.length(), inputLength);
    return completed;
}

bool bgonav::tightenCorners(og::PathGeometric &path, const KinematicConstraints &constraints, unsigned int rounds,
                            const ob::PlannerTerminationCondition &ptc, double clearanceMargin)
{
    const ob::SpaceInformationPtr &si = path.getSpaceInformation();
    if (!PositionAccess::supports(*si->getStateSpace()))
        return true;
    const PositionAccess access(*si->getStateSpace());
    const ob::StateSpacePtr &space = si->getStateSpace();
    ob::State *p = si->allocState();
    ob::State *q = si->allocState();
    // P and Q lie on valid motions U -> V and V -> W: under exact validation P is valid and U -> P, Q -> W are
    // valid; a sampling validator checks a sub-segment at other points than the whole one, so it must be asked.
    const bool exact = exactWorldValidation(*si);
    const MarginMotionCheck check(si, clearanceMargin);
    bool completed = true;
    // Cut resolution and the per-round stop: 5e-4 of the input length (0.06 m on a 115 m path). A cut shorter
    // than the resolution changes the length by less than that, and a round that gains less than it is the last.
    const double resolution = std::max(5e-4 * path.length(), 1e-9);
    for (unsigned int round = 0; round < rounds && completed; ++round)
    {
        const double before = path.length();
        bool cut = false;
        std::vector<ob::State *> &s = path.getStates();
        for (std::size_t i = 1; i + 1 < s.size(); ++i)
        {
            if (ptc)
            {
                completed = false;
                break;
            }
            const Eigen::Vector3d u = access.get(s[i - 1]), v = access.get(s[i]), w = access.get(s[i + 1]);
            auto feasible = [&](double t)
            {
                space->interpolate(s[i], s[i - 1], t, p);
                space->interpolate(s[i], s[i + 1], t, q);
                if (constraints.any())
                {
                    const Eigen::Vector3d pp = access.get(p), qq = access.get(q);
                    if (!constraints.segmentAllowed(u, pp, false) || !constraints.segmentAllowed(pp, qq, false) ||
                        !constraints.segmentAllowed(qq, w, i + 2 == s.size()) || !constraints.turnAllowed(u, pp, qq) ||
                        !constraints.turnAllowed(pp, qq, w))
                        return false;
                    if (i >= 2 && !constraints.turnAllowed(access.get(s[i - 2]), u, pp))
                        return false;
                    if (i + 2 < s.size() && !constraints.turnAllowed(qq, w, access.get(s[i + 2])))
                        return false;
                }
                // A motion validator may assume its first state valid (OMPL's discrete one does), so P is
                // checked on its own.
                return (exact || si->isValid(p)) && check(p, q);
            };
            // P and Q at the same fraction t of both legs make PQ = t |u - w|, so the cut shortens the path by
            // exactly t * gain, gain = |u - v| + |v - w| - |u - w|. Bisection runs until the bracket is worth
            // less than kCutPrecision of the resolution in length; a corner whose whole cut is worth less is left
            // as it is (no check), and the smallest useful cut is tried first, so a corner that is already taut
            // (every round after the first has many) costs one motion check.
            const double gain = (v - u).norm() + (w - v).norm() - (w - u).norm();
            if (!(gain > kCutPrecision * resolution))
                continue;
            const double minCut = std::min(0.5, kCutPrecision * resolution / gain);
            if (!feasible(minCut))
                continue;
            double lo = minCut, hi = 1.;
            bool pqAtLo = true;  // p and q hold the cut points of lo (the last feasible() call was at lo)
            while ((hi - lo) * gain > kCutPrecision * resolution)
            {
                const double mid = 0.5 * (lo + hi);
                pqAtLo = feasible(mid);
                (pqAtLo ? lo : hi) = mid;
            }
            if ((v - u).norm() * lo < 1e-6)
                continue;
            if (!pqAtLo)
            {
                // lo passed feasible() already; only its cut points are needed again.
                space->interpolate(s[i], s[i - 1], lo, p);
                space->interpolate(s[i], s[i + 1], lo, q);
            }
            if (!exact && (!si->checkMotion(s[i - 1], p) || !si->checkMotion(q, s[i + 1])))
                continue;
            // p and q hold the cut points of lo.
            ob::State *np = si->cloneState(p);
            ob::State *nq = si->cloneState(q);
            si->freeState(s[i]);
            s[i] = np;
            s.insert(s.begin() + static_cast<std::ptrdiff_t>(i) + 1, nq);
            ++i;  // continue after Q; the next corner sees Q as its predecessor
            cut = true;
        }
        // A round that cut nothing left the path as it was: no vertex became redundant, no later round differs.
        if (!cut)
            break;
        dropRedundantVertices(path, constraints, access, check, ptc);
        if (before - path.length() < resolution)
            break;
    }

    si->freeState(p);
    si->freeState(q);
    return completed && !ptc;
}

bool bgonav::isPathValidInOrder(const og::PathGeometric &path)
{
    const ob::SpaceInformationPtr &si = path.getSpaceInformation();
    const std::size_t n = path.getStateCount();
    if (n == 0 || !si->isValid(path.getState(0)))
        return false;
    for (std::size_t i = 0; i + 1 < n; ++i)
        if (!si->checkMotion(path.getState(i), path.getState(i + 1)))
            return false;
    return true;
}

void bgonav::postProcessPath(og::PathGeometric &path, const PostProcessingSteps &steps,
                             const KinematicConstraints &constraints, const ob::PlannerTerminationCondition &ptc)
{
    // Each stage is kept only if the whole path is still valid under the problem's own motion validator,
    // checked in path order; otherwise the path of the stage before is restored. With an exact validator
    // this never triggers (each stage checks every motion it creates), so the check is skipped; with a sampling
    // one (OMPL's discrete validator) a moved vertex can land between two samples of an earlier check, and the
    // promise "the returned path is valid" must still hold.
    const bool exact = exactWorldValidation(*path.getSpaceInformation());
    PostProcessingTimes *times = steps.times;
    if (times)
        ++times->calls;
    auto slot = [times](double PostProcessingTimes::*member) { return times ? &(times->*member) : nullptr; };
    auto stage = [&](const char *name, double *timeSlot, auto &&apply)
    {
        if (exact)
        {
            StageTimer timer(timeSlot);
            apply();
            return;
        }
        og::PathGeometric before(path);
        {
            StageTimer timer(timeSlot);
            apply();
        }
        StageTimer timer(slot(&PostProcessingTimes::revalidation));
        if (!isPathValidInOrder(path))
        {
            OMPL_WARN("bgonav::postProcessPath: %s made the path invalid under the motion validator; undone", name);
            path = before;
        }
    };
    const bool positional = PositionAccess::supports(*path.getSpaceInformation()->getStateSpace());
    const double margin = resolvedClearanceMargin(*path.getSpaceInformation(), steps.clearanceMargin);
    if (steps.prune && !ptc)
        stage("pruning", slot(&PostProcessingTimes::prune), [&] { greedyPrune(path, constraints, ptc, margin); });
    if (steps.prune && steps.tighten && positional && !ptc)
        stage("corner tightening", slot(&PostProcessingTimes::tighten),
              [&] { tightenCorners(path, constraints, 4, ptc, margin); });
    if (steps.smooth && positional && !ptc)
    {
        BSplineOptions options;
        options.times = times;
        options.clearanceMargin = margin;
        stage("B-spline smoothing", nullptr, [&] { clampedBSplineSmooth(path, constraints, options, ptc); });
    }
}
