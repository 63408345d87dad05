#include "bgonav/ompl_plugins/GridSearch.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include "bgonav/ompl_plugins/LatticePlanning.h"

namespace
{
    ompl::base::PlannerStatus noPathStatus()
    {
#if OMPL_MAJOR_VERSION > 1 || (OMPL_MAJOR_VERSION == 1 && OMPL_MINOR_VERSION >= 6)
        return ompl::base::PlannerStatus::INFEASIBLE;
#else
        return ompl::base::PlannerStatus::TIMEOUT;
#endif
    }
}  // namespace

bgonav::GridSearch::GridSearch(const ompl::base::SpaceInformationPtr &si, const std::string &name, bool useHeuristic)
  : ompl::base::Planner(si, name), useHeuristic_(useHeuristic)
{
    specs_.recognizedGoal = ompl::base::GOAL_ANY;
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = false;  // shortest on the lattice, but blind to the optimization objective
    specs_.directed = true;
    specs_.provingSolutionNonExistence = false;  // exhaustion proves it for the lattice only
    declareParam<double>("resolution", this, &GridSearch::setResolution, &GridSearch::getResolution,
                         "0.:0.1:100.");
}

bgonav::GridSearch::~GridSearch()
{
    freeDataStates();
    for (auto *s : {stateU_, stateV_, stateW_})
        if (s)
            si_->freeState(s);
}

void bgonav::GridSearch::setResolution(double resolution)
{
    if (!std::isfinite(resolution) || resolution < 0.0)
    {
        OMPL_WARN("%s: resolution must be >= 0 (0 = automatic); keeping %g", getName().c_str(), resolution_);
        return;
    }
    resolution_ = resolution;
    searching_ = false;
}

void bgonav::GridSearch::setup()
{
    Planner::setup();
    setupLatticePlanner(*this, resolution_, {&stateU_, &stateV_, &stateW_});
}

void bgonav::GridSearch::clear()
{
    Planner::clear();
    searching_ = false;
    if (!dense_)
    {
        records_.clear();
        slotNodes_.clear();
        slotIndex_.clear();
    }
    resetSearch();
    freeDataStates();
}

void bgonav::GridSearch::resetSearch()
{
    open_.clear();
    bestGoalCost_ = std::numeric_limits<double>::infinity();
    bestGoalSlot_ = none;
    bestGoalState_ = -1;
    expanded_ = 0;
    motionChecks_ = 0;
    exhausted_ = false;
}

std::uint32_t bgonav::GridSearch::slotOf(std::uint64_t node)
{
    if (dense_)
    {
        Record &r = records_[node];
        if (r.stamp != stamp_)
            r = Record{std::numeric_limits<double>::infinity(), none, stamp_, 0};
        return std::uint32_t(node);
    }
    auto inserted = slotIndex_.try_emplace(node, std::uint32_t(records_.size()));
    if (inserted.second)
    {
        records_.push_back(Record{std::numeric_limits<double>::infinity(), none, stamp_, 0});
        slotNodes_.push_back(node);
    }
    return inserted.first->second;
}

bool bgonav::GridSearch::nodeValid(std::uint32_t slot, const Lattice::Coord &c)
{
    Record &r = records_[slot];
    if (!(r.flags & KNOWN))
    {
        lattice_.toState(c, stateW_);
        r.flags |= KNOWN | (si_->isValid(stateW_) ? VALID : 0);
    }
    return (r.flags & VALID) != 0;
}

namespace
{
    template <typename Entry>
    bool lowerPriority(const Entry &a, const Entry &b)
    {
        // Min-heap on f; among equal f the deeper node (larger g) first, which saves expansions on ties.
        return a.f > b.f || (a.f == b.f && a.g < b.g);
    }
}  // namespace

void bgonav::GridSearch::pushOpen(double f, double g, std::uint32_t slot)
{
    open_.push_back(OpenEntry{f, g, slot});
    std::push_heap(open_.begin(), open_.end(), lowerPriority<OpenEntry>);
}

ompl::base::PlannerStatus bgonav::GridSearch::startSearch(const ompl::base::PlannerTerminationCondition &ptc)
{
    const ompl::base::State *start = nullptr;
    const ompl::base::PlannerStatus status = anchorLattice(*this, pis_, resolution_, ptc, lattice_, goal_, start);
    if (status != ompl::base::PlannerStatus::UNKNOWN)
        return status;

    const bool wasDense = dense_ && !records_.empty();
    dense_ = lattice_.nodeCount() <= denseNodeLimit;
    if (dense_)
    {
        if (!wasDense || records_.size() != lattice_.nodeCount())
        {
            records_.assign(lattice_.nodeCount(), Record{0.0, none, 0, 0});
            stamp_ = 0;
        }
        if (++stamp_ == 0)  // wrapped: forget every old record
        {
            for (auto &r : records_)
                r.stamp = 0;
            stamp_ = 1;
        }
    }
    else
    {
        records_.clear();
        slotNodes_.clear();
        slotIndex_.clear();
    }
    resetSearch();

    const std::uint32_t s = slotOf(lattice_.index(lattice_.anchorCoord()));
    records_[s].g = 0.0;
    records_[s].flags = KNOWN | VALID;
    const auto *values = start->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    pushOpen(useHeuristic_ ? goal_.lowerBound(values, start) : 0.0, 0.0, s);
    searching_ = true;
    return ompl::base::PlannerStatus::UNKNOWN;
}

ompl::base::PlannerStatus bgonav::GridSearch::solve(const ompl::base::PlannerTerminationCondition &ptc)
{
    checkValidity();
    if (!latticePlannerReady(*this, stateU_))
        return ompl::base::PlannerStatus::ABORT;
    if (!searching_)
    {
        const ompl::base::PlannerStatus status = startSearch(ptc);
        if (status != ompl::base::PlannerStatus::UNKNOWN)
            return status;
    }

    const ompl::base::Goal &goal = goal_.goal();
    const unsigned int dim = lattice_.dimension();
    const double connectRadius = lattice_.resolution() * std::sqrt(double(dim)) * (1.0 + 1e-9);
    const auto &moves = lattice_.moves();
    double p[3] = {0.0, 0.0, 0.0};
    unsigned int poll = 0;
    bool interrupted = false;

    while (!open_.empty())
    {
        if ((++poll & 15u) == 0 && ptc)
        {
            interrupted = true;
            break;
        }
        const OpenEntry top = open_.front();
        if (top.f >= bestGoalCost_)
            break;
        std::pop_heap(open_.begin(), open_.end(), lowerPriority<OpenEntry>);
        open_.pop_back();
        {
            Record &r = records_[top.slot];
            if ((r.flags & CLOSED) || top.g != r.g)
                continue;  // stale entry
            r.flags |= CLOSED;
        }
        ++expanded_;
        const double g = top.g;
        const Lattice::Coord cu = lattice_.coord(nodeOf(top.slot));
        lattice_.toState(cu, stateU_);

        if (goal.isSatisfied(stateU_))
        {
            bestGoalCost_ = g;  // g < bestGoalCost_ holds, since f >= g
            bestGoalSlot_ = top.slot;
            bestGoalState_ = -1;
            continue;
        }
        for (unsigned int i = 0; i < dim; ++i)
            p[i] = lattice_.position(cu, i);
        for (std::size_t i = 0; i < goal_.states().size(); ++i)
        {
            const double d = goal_.distanceTo(p, i);
            if (d > connectRadius || g + d >= bestGoalCost_)
                continue;
            ++motionChecks_;
            if (si_->checkMotion(stateU_, goal_.states()[i]))
            {
                bestGoalCost_ = g + d;
                bestGoalSlot_ = top.slot;
                bestGoalState_ = int(i);
            }
        }

        for (const auto &m : moves)
        {
            Lattice::Coord cv;
            if (!lattice_.step(cu, m, cv))
                continue;
            const double gv = g + m.length;
            const std::uint32_t sv = slotOf(lattice_.index(cv));
            {
                const Record &rv = records_[sv];
                if ((rv.flags & CLOSED) || gv >= rv.g)
                    continue;
            }
            if (!nodeValid(sv, cv))
                continue;
            bool cornersValid = true;
            for (int c : m.corners)
            {
                Lattice::Coord cc;
                lattice_.step(cu, moves[c], cc);
                if (!nodeValid(slotOf(lattice_.index(cc)), cc))
                {
                    cornersValid = false;
                    break;
                }
            }
            if (!cornersValid)
                continue;
            lattice_.toState(cv, stateV_);
            ++motionChecks_;
            if (!si_->checkMotion(stateU_, stateV_))
                continue;
            Record &rv = records_[sv];  // fetched again: slotOf() may have grown records_
            rv.g = gv;
            rv.parent = top.slot;
            double h = 0.0;
            if (useHeuristic_)
            {
                for (unsigned int i = 0; i < dim; ++i)
                    p[i] = lattice_.position(cv, i);
                h = goal_.lowerBound(p, stateV_);
            }
            pushOpen(gv + h, gv, sv);
        }
    }

    if (interrupted && bestGoalSlot_ == none)
    {
        OMPL_INFORM("%s: interrupted after %llu expansions; the next solve() continues", getName().c_str(),
                    static_cast<unsigned long long>(expanded_));
        return ompl::base::PlannerStatus::TIMEOUT;
    }
    searching_ = false;
    if (bestGoalSlot_ != none)
    {
        publishSolution();
        OMPL_INFORM("%s: path of length %g after %llu expansions", getName().c_str(), bestGoalCost_,
                    static_cast<unsigned long long>(expanded_));
        return ompl::base::PlannerStatus::EXACT_SOLUTION;
    }
    exhausted_ = true;
    OMPL_INFORM("%s: no lattice path exists (open set empty after %llu expansions)", getName().c_str(),
                static_cast<unsigned long long>(expanded_));
    return noPathStatus();
}

void bgonav::GridSearch::publishSolution()
{
    std::vector<std::uint32_t> chain;
    for (std::uint32_t s = bestGoalSlot_; s != none; s = records_[s].parent)
        chain.push_back(s);
    auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    {
        lattice_.toState(lattice_.coord(nodeOf(*it)), stateW_);
        path->append(stateW_);
    }
    if (bestGoalState_ >= 0)
        path->append(goal_.states()[bestGoalState_]);
    pdef_->addSolutionPath(path, false, 0.0, getName());
}

void bgonav::GridSearch::freeDataStates() const
{
    for (auto *s : dataStates_)
        si_->freeState(s);
    dataStates_.clear();
}

void bgonav::GridSearch::getPlannerData(ompl::base::PlannerData &data) const
{
    Planner::getPlannerData(data);
    data.properties["expanded nodes INTEGER"] = std::to_string(expanded_);
    data.properties["motion checks INTEGER"] = std::to_string(motionChecks_);
    data.properties["search exhausted BOOLEAN"] = exhausted_ ? "1" : "0";
    data.properties["lattice resolution REAL"] = std::to_string(lattice_.resolution());
    if (records_.empty() || expanded_ == 0)
        return;

    freeDataStates();
    std::unordered_map<std::uint32_t, const ompl::base::State *> stateOf;
    auto state = [&](std::uint32_t slot)
    {
        auto it = stateOf.find(slot);
        if (it != stateOf.end())
            return it->second;
        ompl::base::State *s = si_->allocState();
        lattice_.toState(lattice_.coord(nodeOf(slot)), s);
        dataStates_.push_back(s);
        stateOf.emplace(slot, s);
        return static_cast<const ompl::base::State *>(s);
    };
    for (std::uint32_t slot = 0; slot < records_.size(); ++slot)
    {
        const Record &r = records_[slot];
        if (r.stamp != stamp_ || !(r.flags & CLOSED))
            continue;
        if (r.parent == none)
            data.addStartVertex(ompl::base::PlannerDataVertex(state(slot)));
        else
            data.addEdge(ompl::base::PlannerDataVertex(state(r.parent)), ompl::base::PlannerDataVertex(state(slot)));
    }
    if (bestGoalSlot_ != none)
    {
        if (bestGoalState_ >= 0)
        {
            const ompl::base::State *g = goal_.states()[bestGoalState_];
            data.addGoalVertex(ompl::base::PlannerDataVertex(g));
            data.addEdge(ompl::base::PlannerDataVertex(state(bestGoalSlot_)), ompl::base::PlannerDataVertex(g));
        }
        else
            data.addGoalVertex(ompl::base::PlannerDataVertex(state(bestGoalSlot_)));
    }
}
