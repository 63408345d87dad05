#include "bgonav/ompl_plugins/PathPostProcessing.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "bgonav/ompl_plugins/PositionAccess.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    std::vector<Eigen::Vector3d> positionsOf(const og::PathGeometric &path, const bgonav::PositionAccess &access)
    {
        std::vector<Eigen::Vector3d> p;
        p.reserve(path.getStateCount());
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            p.push_back(access.get(path.getState(i)));
        return p;
    }

    /** Clamped knot vector for `count` control points: degree+1 zeros, 1 .. spans-1, degree+1 times spans. */
    std::vector<double> clampedKnots(int count, int degree)
    {
        const int spans = count - degree;
        std::vector<double> knots;
        knots.reserve(count + degree + 1);
        for (int i = 0; i <= degree; ++i)
            knots.push_back(0.);
        for (int i = 1; i < spans; ++i)
            knots.push_back(i);
        for (int i = 0; i <= degree; ++i)
            knots.push_back(spans);
        return knots;
    }

    /** C(u) = Σ P_i N_{i,degree}(u) with the Cox–de Boor recursion; u in knot units [0, spans]. */
    Eigen::Vector3d evaluate(const std::vector<Eigen::Vector3d> &ctrl, const std::vector<double> &knots, int degree,
                             double u)
    {
        const int count = static_cast<int>(ctrl.size());
        if (u >= knots.back())
            return ctrl.back();
        if (u <= knots.front())
            return ctrl.front();
        // Degree 0: the indicator of the half-open knot interval containing u.
        std::vector<double> basis(knots.size() - 1, 0.);
        for (std::size_t i = 0; i + 1 < knots.size(); ++i)
            basis[i] = (knots[i] <= u && u < knots[i + 1]) ? 1. : 0.;
        for (int d = 1; d <= degree; ++d)
        {
            for (std::size_t i = 0; i + d + 1 < knots.size(); ++i)
            {
                double value = 0.;
                const double leftDen = knots[i + d] - knots[i];
                if (leftDen > 0.)
                    value += (u - knots[i]) / leftDen * basis[i];
                const double rightDen = knots[i + d + 1] - knots[i + 1];
                if (rightDen > 0.)
                    value += (knots[i + d + 1] - u) / rightDen * basis[i + 1];
                basis[i] = value;
            }
        }
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (int i = 0; i < count; ++i)
            c += basis[i] * ctrl[i];
        return c;
    }

    void freeStates(const ob::SpaceInformationPtr &si, std::vector<ob::State *> &states)
    {
        for (auto *s : states)
            si->freeState(s);
        states.clear();
    }
}  // namespace

bool bgonav::greedyPrune(og::PathGeometric &path, const KinematicConstraints &constraints,
                         const ob::PlannerTerminationCondition &ptc)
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
            if (si->checkMotion(s[j], s[cur]))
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
                            const ob::PlannerTerminationCondition &ptc)
{
    const ob::SpaceInformationPtr &si = path.getSpaceInformation();
    if (!PositionAccess::supports(*si->getStateSpace()))
        return true;
    const PositionAccess access(*si->getStateSpace());
    const ob::StateSpacePtr &space = si->getStateSpace();
    ob::State *p = si->allocState();
    ob::State *q = si->allocState();
    bool completed = true;
    for (unsigned int round = 0; round < rounds && completed; ++round)
    {
        const double before = path.length();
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
                return si->checkMotion(p, q);
            };
            double lo = 0., hi = 1.;
            for (int k = 0; k < 12; ++k)
            {
                const double mid = 0.5 * (lo + hi);
                (feasible(mid) ? lo : hi) = mid;
            }
            if (lo < 1e-3 || !feasible(lo) || (v - u).norm() * lo < 1e-6)
                continue;
            // feasible(lo) left the cut points in p and q.
            ob::State *np = si->cloneState(p);
            ob::State *nq = si->cloneState(q);
            si->freeState(s[i]);
            s[i] = np;
            s.insert(s.begin() + static_cast<std::ptrdiff_t>(i) + 1, nq);
            ++i;  // continue after Q; the next corner sees Q as its predecessor
        }
        greedyPrune(path, constraints, ptc);
        if (before - path.length() < 1e-6 * before)
            break;
    }
    si->freeState(p);
    si->freeState(q);
    return completed && !ptc;
}

Eigen::Vector3d bgonav::evaluateClampedBSpline(const std::vector<Eigen::Vector3d> &controlPoints, int degree,
                                               double u)
{
    const int count = static_cast<int>(controlPoints.size());
    degree = std::max(0, std::min(degree, count - 1));
    const std::vector<double> knots = clampedKnots(count, degree);
    return evaluate(controlPoints, knots, degree, u * (count - degree));
}

bool bgonav::clampedBSplineSmooth(og::PathGeometric &path, const KinematicConstraints &constraints,
                                  const BSplineOptions &options, const ob::PlannerTerminationCondition &ptc)
{
    const std::size_t n = path.getStateCount();
    if (n < 3)
        return false;
    const ob::SpaceInformationPtr &si = path.getSpaceInformation();
    const PositionAccess access(*si->getStateSpace());
    const std::vector<Eigen::Vector3d> vertex = positionsOf(path, access);
    const std::vector<ob::State *> &input = path.getStates();
    double polylineLength = 0.;
    for (std::size_t i = 0; i + 1 < n; ++i)
        polylineLength += (vertex[i + 1] - vertex[i]).norm();
    const double maxChord =
        options.maxChordLength > 0. ? options.maxChordLength : std::max(polylineLength / 100., 1e-6);

    std::vector<int> multiplicity(n, 1);
    std::vector<ob::State *> samples;
    for (unsigned int round = 0; round < options.maxRepairRounds; ++round)
    {
        if (ptc)
            return false;
        std::vector<Eigen::Vector3d> ctrl;
        std::vector<std::size_t> origin;
        for (std::size_t i = 0; i < n; ++i)
            for (int m = 0; m < multiplicity[i]; ++m)
            {
                ctrl.push_back(vertex[i]);
                origin.push_back(i);
            }
        const int count = static_cast<int>(ctrl.size());
        const int degree = std::min(3, count - 1);
        const int spans = count - degree;
        const std::vector<double> knots = clampedKnots(count, degree);

        // Sample every span including both of its ends, so that points the curve interpolates (triple control
        // points sit at span ends) are samples and no chord cuts a polyline corner.
        std::vector<Eigen::Vector3d> pos;
        std::vector<double> param;
        std::vector<int> spanOfSample;
        for (int k = 0; k < spans; ++k)
        {
            double polygon = 0.;
            for (int j = 0; j < degree; ++j)
                polygon += (ctrl[k + j + 1] - ctrl[k + j]).norm();
            const int pieces = std::max(2, static_cast<int>(std::ceil(polygon / maxChord)));
            for (int q = (k == 0 ? 0 : 1); q <= pieces; ++q)
            {
                const double u = k + static_cast<double>(q) / pieces;
                const Eigen::Vector3d c = evaluate(ctrl, knots, degree, u);
                if (!pos.empty() && (c - pos.back()).norm() < 1e-9)
                    continue;
                pos.push_back(c);
                param.push_back(u);
                spanOfSample.push_back(k);
            }
        }
        if (pos.size() < 2)
            return false;

        freeStates(si, samples);
        for (std::size_t i = 0; i < pos.size(); ++i)
        {
            ob::State *st = si->allocState();
            if (i == 0)
                si->copyState(st, input.front());
            else if (i + 1 == pos.size())
                si->copyState(st, input.back());
            else
            {
                const double t = param[i] / spans * static_cast<double>(n - 1);
                const std::size_t j = std::min(static_cast<std::size_t>(t), n - 2);
                si->getStateSpace()->interpolate(input[j], input[j + 1], t - static_cast<double>(j), st);
                access.set(st, pos[i]);
            }
            samples.push_back(st);
        }
        pos.front() = vertex.front();
        pos.back() = vertex.back();

        std::set<int> badSpans;
        for (std::size_t i = 0; i + 1 < samples.size(); ++i)
        {
            if (ptc)
            {
                freeStates(si, samples);
                return false;
            }
            bool ok = constraints.segmentAllowed(pos[i], pos[i + 1], true);
            if (ok && i > 0)
                ok = constraints.turnAllowed(pos[i - 1], pos[i], pos[i + 1]);
            if (ok)
                ok = si->checkMotion(samples[i], samples[i + 1]);
            if (!ok)
            {
                badSpans.insert(spanOfSample[i + 1]);
                badSpans.insert(spanOfSample[i]);
            }
        }
        if (badSpans.empty())
        {
            std::vector<ob::State *> &states = path.getStates();
            for (auto *s : states)
                si->freeState(s);
            states.swap(samples);
            return true;
        }
        bool changed = false;
        for (int k : badSpans)
            for (int j = 0; j <= degree; ++j)
            {
                const std::size_t v = origin[k + j];
                if (v > 0 && v + 1 < n && multiplicity[v] < 3)
                {
                    ++multiplicity[v];
                    changed = true;
                }
            }
        if (!changed)
            break;
    }
    freeStates(si, samples);
    return false;
}
