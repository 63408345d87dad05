// The clamped cubic B-spline of thesis §3.2.3 / docs/thesis.md §8 (declared in PathPostProcessing.h).

#include <algorithm>
#include <limits>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>
#include <ompl/base/SpaceInformation.h>

#include "bgonav/ompl_plugins/ClearanceMargin.h"
#include "bgonav/ompl_plugins/PathPostProcessing.h"
#include "bgonav/ompl_plugins/PositionAccess.h"
#include "bgonav/ompl_plugins/WorldValidity.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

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

    /** One span of the curve with its own copy of the knots that shape it, shifted to [0, 1] (knots are
        integers, so the shift is exact). The result depends only on the span's control points and knots, so a
        span that a repair round did not touch gives bit-identical samples, and their chord checks are reused. */
    class Span
    {
    public:
        Span(const std::vector<Eigen::Vector3d> &ctrl, const std::vector<double> &knots, int degree, int k)
          : degree_(degree)
        {
            for (int j = 0; j <= degree; ++j)
                d0_[j] = ctrl[k + j];
            // de Boor with span index s = k + degree uses knots s-degree+1 .. s+degree.
            for (int i = 1; i <= 2 * degree; ++i)
                t_[i] = knots[k + i] - k;
        }

        /** de Boor's algorithm at local x in [0, 1]. */
        Eigen::Vector3d at(double x) const
        {
            Eigen::Vector3d d[4];
            for (int j = 0; j <= degree_; ++j)
                d[j] = d0_[j];
            for (int r = 1; r <= degree_; ++r)
                for (int j = degree_; j >= r; --j)
                {
                    const double den = t_[j + 1 + degree_ - r] - t_[j];
                    const double alpha = den > 0. ? (x - t_[j]) / den : 0.;
                    d[j] = (1. - alpha) * d[j - 1] + alpha * d[j];
                }
            return d[degree_];
        }

        /** True when the control points of this span are collinear (the span is a straight segment). */
        bool straight() const
        {
            const Eigen::Vector3d axis = d0_[degree_] - d0_[0];
            const double len = axis.norm();
            if (len < 1e-12)
                return false;
            for (int j = 1; j < degree_; ++j)
                if ((d0_[j] - d0_[0]).cross(axis).norm() > 1e-9 * len * len)
                    return false;
            return true;
        }

    private:
        int degree_;
        Eigen::Vector3d d0_[4];
        double t_[8]{};
    };

    double turnAngle(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c)
    {
        const Eigen::Vector3d u = b - a, v = c - b;
        const double nu = u.norm(), nv = v.norm();
        if (nu < 1e-12 || nv < 1e-12)
            return 0.;
        return std::acos(std::clamp(u.dot(v) / (nu * nv), -1., 1.));
    }

    struct SampleTolerance
    {
        double chordError;  ///< distance of the piece's parameter midpoint from its chord
        double turn;        ///< radians between the two half-chords
        double maxChord;    ///< +inf when off
    };

    /** Appends the samples of span (x in (x0, x1]) by recursive subdivision until each piece is within tol. */
    void subdivide(const Span &span, double x0, const Eigen::Vector3d &c0, double x1, const Eigen::Vector3d &c1,
                   const SampleTolerance &tol, int depth, std::vector<Eigen::Vector3d> &pos, std::vector<double> &param)
    {
        const double xm = 0.5 * (x0 + x1);
        const Eigen::Vector3d cm = span.at(xm);
        const Eigen::Vector3d chord = c1 - c0;
        const double len = chord.norm();
        const double error = len > 1e-12 ? (cm - c0).cross(chord).norm() / len : (cm - c0).norm();
        if (depth < 16 && (error > tol.chordError || len > tol.maxChord || turnAngle(c0, cm, c1) > tol.turn))
        {
            subdivide(span, x0, c0, xm, cm, tol, depth + 1, pos, param);
            subdivide(span, xm, cm, x1, c1, tol, depth + 1, pos, param);
            return;
        }
        pos.push_back(c1);
        param.push_back(x1);
    }

    void freeStates(const ob::SpaceInformationPtr &si, std::vector<ob::State *> &states)
    {
        for (auto *s : states)
            si->freeState(s);
        states.clear();
    }

    /** Chord checks, remembered by the bytes of both states and the kind of check: a chord re-sampled
        bit-identically in a later repair round is not checked again (same states, same deterministic validator,
        same answer). A curved chord keeps the clearance margin; a chord of a straight span lies on the input
        polyline and gets the plain check, or none under exact validation (a part of a valid motion is valid). */
    class ChordCache
    {
    public:
        ChordCache(const ob::SpaceInformationPtr &si, double margin)
          : si_(si), bytes_(si->getStateSpace()->getSerializationLength()), margin_(si, margin),
            exact_(bgonav::exactWorldValidation(*si))
        {
        }

        bool checkMotion(const ob::State *a, const ob::State *b, bool onPolyline)
        {
            if (onPolyline && exact_)
                return true;
            std::string key(2 * bytes_ + 1, '\0');
            si_->getStateSpace()->serialize(&key[0], a);
            si_->getStateSpace()->serialize(&key[bytes_], b);
            key.back() = onPolyline ? 'p' : 'c';
            const auto it = known_.find(key);
            if (it != known_.end())
                return it->second;
            const bool valid = onPolyline ? si_->checkMotion(a, b) : margin_(a, b);
            known_.emplace(std::move(key), valid);
            return valid;
        }

    private:
        const ob::SpaceInformationPtr &si_;
        std::size_t bytes_;
        bgonav::MarginMotionCheck margin_;
        bool exact_;
        std::unordered_map<std::string, bool> known_;
    };
}  // namespace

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
    std::vector<Eigen::Vector3d> vertex;
    vertex.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        vertex.push_back(access.get(path.getState(i)));
    const std::vector<ob::State *> &input = path.getStates();
    double polylineLength = 0.;
    for (std::size_t i = 0; i + 1 < n; ++i)
        polylineLength += (vertex[i + 1] - vertex[i]).norm();
    SampleTolerance tol;
    tol.chordError = options.chordTolerance > 0. ? options.chordTolerance : std::max(2e-4 * polylineLength, 1e-9);
    tol.turn = options.maxSampleTurn > 0. ? options.maxSampleTurn * kPi / 180. : kPi;
    // Coarse samples must not create turns the dense curve would not have.
    if (constraints.maxTurnAngle > 0.)
        tol.turn = std::min(tol.turn, 0.5 * constraints.maxTurnAngle);
    tol.maxChord = options.maxChordLength > 0. ? options.maxChordLength : std::numeric_limits<double>::infinity();

    ChordCache cache(si, options.clearanceMargin);
    std::vector<int> multiplicity(n, 1);
    std::vector<ob::State *> samples;
    // Per-round buffers, declared once so that later rounds reuse their memory.
    std::vector<Eigen::Vector3d> ctrl, pos, spanPos;
    std::vector<std::size_t> origin;
    std::vector<double> param, spanParam;
    std::vector<int> spanOfSample;
    std::vector<char> straightSpan;
    for (unsigned int round = 0; round < options.maxRepairRounds; ++round)
    {
        if (ptc)
            return false;
        PostProcessingTimes *times = options.times;
        if (times && round > 0)
            ++times->repairRounds;
        StageTimer timer(times ? (round == 0 ? &times->spline : &times->repair) : nullptr);
        ctrl.clear();
        origin.clear();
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

        // Every span is sampled including both of its ends, so that points the curve interpolates (triple
        // control points sit at span ends) are samples and no chord cuts a polyline corner. A curved span gets
        // at least two pieces, a straight one (e.g. next to a triple control point) one.
        pos.clear();
        param.clear();
        spanOfSample.clear();
        straightSpan.assign(static_cast<std::size_t>(spans), 0);
        for (int k = 0; k < spans; ++k)
        {
            const Span span(ctrl, knots, degree, k);
            straightSpan[static_cast<std::size_t>(k)] = span.straight();
            const Eigen::Vector3d c0 = span.at(0.), c1 = span.at(1.);
            if (pos.empty())
            {
                pos.push_back(c0);
                param.push_back(0.);
                spanOfSample.push_back(0);
            }
            spanPos.clear();
            spanParam.clear();
            if (straightSpan[static_cast<std::size_t>(k)])
                subdivide(span, 0., c0, 1., c1, tol, 0, spanPos, spanParam);
            else
            {
                const Eigen::Vector3d cm = span.at(0.5);
                subdivide(span, 0., c0, 0.5, cm, tol, 1, spanPos, spanParam);
                subdivide(span, 0.5, cm, 1., c1, tol, 1, spanPos, spanParam);
            }
            for (std::size_t q = 0; q < spanPos.size(); ++q)
            {
                if ((spanPos[q] - pos.back()).norm() < 1e-9)
                    continue;
                pos.push_back(spanPos[q]);
                param.push_back(k + spanParam[q]);
                spanOfSample.push_back(k);
            }
        }
        if (pos.size() < 2)
        {
            freeStates(si, samples);
            return false;
        }

        // The states of the last round are reused (the chord cache keys on their contents, not on them).
        while (samples.size() > pos.size())
        {
            si->freeState(samples.back());
            samples.pop_back();
        }
        while (samples.size() < pos.size())
            samples.push_back(si->allocState());
        for (std::size_t i = 0; i < pos.size(); ++i)
        {
            ob::State *st = samples[i];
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
        }
        pos.front() = vertex.front();
        pos.back() = vertex.back();

        timer.switchTo(times ? (round == 0 ? &times->splineValidity : &times->repair) : nullptr);
        std::vector<char> badSpan(static_cast<std::size_t>(spans), 0);
        bool anyBad = false;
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
                ok = cache.checkMotion(samples[i], samples[i + 1],
                                       straightSpan[static_cast<std::size_t>(spanOfSample[i + 1])] != 0);
            if (!ok)
            {
                badSpan[static_cast<std::size_t>(spanOfSample[i + 1])] = 1;
                badSpan[static_cast<std::size_t>(spanOfSample[i])] = 1;
                anyBad = true;
            }
        }
        if (!anyBad)
        {
            std::vector<ob::State *> &states = path.getStates();
            for (auto *s : states)
                si->freeState(s);
            states.swap(samples);
            return true;
        }
        bool changed = false;
        for (int k = 0; k < spans; ++k)
            for (int j = 0; j <= degree && badSpan[static_cast<std::size_t>(k)]; ++j)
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
