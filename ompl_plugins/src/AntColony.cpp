#include "bgonav/ompl_plugins/AntColony.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "bgonav/ompl_plugins/GridSearch.h"
#include "bgonav/ompl_plugins/LatticePlanning.h"

namespace
{
    bool refuse(const std::string &planner, const char *param, double value, bool ok)
    {
        if (!ok)
            OMPL_WARN("%s: invalid value %g for %s; keeping the old value", planner.c_str(), value, param);
        return !ok;
    }
}  // namespace

bgonav::AntColony::AntColony(const ompl::base::SpaceInformationPtr &si) : ompl::base::Planner(si, "AntColony")
{
    specs_.recognizedGoal = ompl::base::GOAL_ANY;
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = false;
    specs_.directed = true;
    declareParam<double>("resolution", this, &AntColony::setResolution, &AntColony::getResolution, "0.:0.1:100.");
    declareParam<int>("ants", this, &AntColony::setAnts, &AntColony::getAnts, "1:1:1000");
    declareParam<int>("iterations", this, &AntColony::setIterations, &AntColony::getIterations,
                               "1:1:100000");
    declareParam<double>("alpha", this, &AntColony::setAlpha, &AntColony::getAlpha, "0.:0.1:10.");
    declareParam<double>("beta", this, &AntColony::setBeta, &AntColony::getBeta, "0.:0.1:20.");
    declareParam<double>("evaporation", this, &AntColony::setEvaporation, &AntColony::getEvaporation,
                         "0.:0.01:1.");
    declareParam<double>("deposit", this, &AntColony::setDeposit, &AntColony::getDeposit, "0.:1.:10000.");
    declareParam<double>("initial_pheromone", this, &AntColony::setInitialPheromone,
                         &AntColony::getInitialPheromone, "0.:0.1:100.");
    declareParam<int>("max_steps", this, &AntColony::setMaxSteps, &AntColony::getMaxSteps,
                               "0:100:1000000");
}

bgonav::AntColony::~AntColony()
{
    freeDataStates();
    for (auto *s : {stateA_, stateB_})
        if (s)
            si_->freeState(s);
}

void bgonav::AntColony::setResolution(double resolution)
{
    if (refuse(getName(), "resolution", resolution, std::isfinite(resolution) && resolution >= 0.0))
        return;
    resolution_ = resolution;
    prepared_ = false;
}
void bgonav::AntColony::setAnts(int ants)
{
    if (!refuse(getName(), "ants", ants, ants >= 1))
        ants_ = ants;
}
void bgonav::AntColony::setIterations(int iterations)
{
    if (!refuse(getName(), "iterations", iterations, iterations >= 1))
        iterations_ = iterations;
}
void bgonav::AntColony::setAlpha(double alpha)
{
    if (!refuse(getName(), "alpha", alpha, std::isfinite(alpha) && alpha >= 0.0))
        alpha_ = alpha;
}
void bgonav::AntColony::setBeta(double beta)
{
    if (!refuse(getName(), "beta", beta, std::isfinite(beta) && beta >= 0.0))
        beta_ = beta;
}
void bgonav::AntColony::setEvaporation(double rho)
{
    if (!refuse(getName(), "evaporation", rho, rho >= 0.0 && rho <= 1.0))
        evaporation_ = rho;
}
void bgonav::AntColony::setDeposit(double q)
{
    if (!refuse(getName(), "deposit", q, std::isfinite(q) && q > 0.0))
        deposit_ = q;
}
void bgonav::AntColony::setInitialPheromone(double tau0)
{
    if (refuse(getName(), "initial_pheromone", tau0, std::isfinite(tau0) && tau0 > 0.0))
        return;
    initialPheromone_ = tau0;
    prepared_ = false;
}
void bgonav::AntColony::setMaxSteps(int steps)
{
    if (refuse(getName(), "max_steps", steps, steps >= 0))
        return;
    maxSteps_ = steps;
    prepared_ = false;
}

void bgonav::AntColony::setup()
{
    Planner::setup();
    setupLatticePlanner(*this, resolution_, {&stateA_, &stateB_});
}

void bgonav::AntColony::clear()
{
    Planner::clear();
    prepared_ = false;
    resetColony();
    freeDataStates();
}

void bgonav::AntColony::resetColony()
{
    trails_.clear();
    nodeValidity_.clear();
    moveValidity_.clear();
    goalValidity_.clear();
    iteration_ = 0;
    successfulAnts_ = 0;
    deadEnds_ = 0;
    bestLength_ = std::numeric_limits<double>::infinity();
    best_ = Walk{};
}

ompl::base::PlannerStatus bgonav::AntColony::prepare(const ompl::base::PlannerTerminationCondition &ptc)
{
    const ompl::base::State *start = nullptr;
    const ompl::base::PlannerStatus status = anchorLattice(*this, pis_, resolution_, ptc, lattice_, goal_, start);
    if (status != ompl::base::PlannerStatus::UNKNOWN)
        return status;
    resetColony();
    startNode_ = lattice_.index(lattice_.anchorCoord());
    nodeValidity_[startNode_] = 1;
    const bool dense = lattice_.nodeCount() <= GridSearch::denseNodeLimit;
    visitStamp_.assign(dense ? lattice_.nodeCount() : 0, 0);
    visitCounter_ = 0;

    if (maxSteps_ > 0)
        stepLimit_ = static_cast<unsigned int>(maxSteps_);
    else
    {
        const auto *values = start->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        const double straight = goal_.lowerBound(values, start) / lattice_.resolution();
        const double limit = std::max(1000.0, 20.0 * (std::ceil(straight) + 1.0));
        stepLimit_ = static_cast<unsigned int>(std::min<double>(limit, double(lattice_.nodeCount())));
    }
    prepared_ = true;
    return ompl::base::PlannerStatus::UNKNOWN;
}

bool bgonav::AntColony::nodeValid(std::uint64_t node)
{
    auto it = nodeValidity_.find(node);
    if (it != nodeValidity_.end())
        return it->second != 0;
    lattice_.toState(lattice_.coord(node), stateB_);
    const bool ok = si_->isValid(stateB_);
    nodeValidity_.emplace(node, ok ? 1 : 0);
    return ok;
}

bool bgonav::AntColony::moveValid(std::uint64_t node, const Lattice::Coord &from, int move)
{
    const std::uint64_t key = node * lattice_.moves().size() + std::uint64_t(move);
    auto it = moveValidity_.find(key);
    if (it != moveValidity_.end())
        return it->second != 0;
    const auto &moves = lattice_.moves();
    Lattice::Coord to;
    bool ok = lattice_.step(from, moves[move], to) && nodeValid(lattice_.index(to));
    for (std::size_t c = 0; ok && c < moves[move].corners.size(); ++c)
    {
        Lattice::Coord corner;
        lattice_.step(from, moves[moves[move].corners[c]], corner);
        ok = nodeValid(lattice_.index(corner));
    }
    if (ok)
    {
        lattice_.toState(from, stateA_);
        lattice_.toState(to, stateB_);
        ok = si_->checkMotion(stateA_, stateB_);
    }
    moveValidity_.emplace(key, ok ? 1 : 0);
    return ok;
}

bool bgonav::AntColony::goalMotionValid(std::uint64_t node, std::size_t goalIndex)
{
    const std::uint64_t key = node * goal_.states().size() + goalIndex;
    auto it = goalValidity_.find(key);
    if (it != goalValidity_.end())
        return it->second != 0;
    lattice_.toState(lattice_.coord(node), stateA_);
    const bool ok = si_->checkMotion(stateA_, goal_.states()[goalIndex]);
    goalValidity_.emplace(key, ok ? 1 : 0);
    return ok;
}

double bgonav::AntColony::pheromone(std::uint64_t node, int move) const
{
    const std::uint64_t key = node * lattice_.moves().size() + std::uint64_t(move);
    auto it = trails_.find(key);
    const double tau = it == trails_.end() ? initialPheromone_ : it->second.tau;
    const std::uint64_t since = it == trails_.end() ? iteration_ : iteration_ - it->second.iteration;
    const double evaporated = since == 0 ? tau : tau * std::pow(1.0 - evaporation_, double(since));
    return std::max(evaporated, initialPheromone_ * 1e-9);
}

bool bgonav::AntColony::walk(Walk &w, const ompl::base::PlannerTerminationCondition &ptc)
{
    w = Walk{};
    const auto &moves = lattice_.moves();
    const unsigned int dim = lattice_.dimension();
    const double connectRadius = lattice_.resolution() * std::sqrt(double(dim)) * (1.0 + 1e-9);
    const bool dense = !visitStamp_.empty();
    std::unordered_map<std::uint64_t, bool> visitedSparse;
    if (dense && ++visitCounter_ == 0)
    {
        std::fill(visitStamp_.begin(), visitStamp_.end(), 0);
        visitCounter_ = 1;
    }
    auto visited = [&](std::uint64_t n) { return dense ? visitStamp_[n] == visitCounter_ : visitedSparse.count(n) > 0; };
    auto visit = [&](std::uint64_t n)
    {
        if (dense)
            visitStamp_[n] = visitCounter_;
        else
            visitedSparse[n] = true;
    };

    std::vector<double> logWeight(moves.size());
    std::vector<int> candidates;
    double p[3] = {0.0, 0.0, 0.0};
    std::uint64_t current = startNode_;
    w.nodes.push_back(current);
    visit(current);
    for (unsigned int step = 0;; ++step)
    {
        const Lattice::Coord cu = lattice_.coord(current);
        lattice_.toState(cu, stateA_);
        if (goal_.goal().isSatisfied(stateA_))
            return true;
        for (unsigned int i = 0; i < dim; ++i)
            p[i] = lattice_.position(cu, i);
        for (std::size_t i = 0; i < goal_.states().size(); ++i)
        {
            const double d = goal_.distanceTo(p, i);
            if (d <= connectRadius && goalMotionValid(current, i))
            {
                w.goalState = int(i);
                w.length += d;
                return true;
            }
        }
        if (step >= stepLimit_ || ((step & 63u) == 63u && ptc))
            return false;

        candidates.clear();
        double maxLog = -std::numeric_limits<double>::infinity();
        for (int m = 0; m < int(moves.size()); ++m)
        {
            Lattice::Coord cv;
            if (!lattice_.step(cu, moves[m], cv))
                continue;
            const std::uint64_t v = lattice_.index(cv);
            if (visited(v) || !moveValid(current, cu, m))
                continue;
            for (unsigned int i = 0; i < dim; ++i)
                p[i] = lattice_.position(cv, i);
            lattice_.toState(cv, stateB_);
            const double toGoal = std::max(goal_.lowerBound(p, stateB_), 1e-6 * lattice_.resolution());
            // log(tau^alpha * eta^beta), eta = 1 / toGoal; logs keep tiny pheromone from underflowing
            logWeight[m] = alpha_ * std::log(pheromone(current, m)) - beta_ * std::log(toGoal);
            maxLog = std::max(maxLog, logWeight[m]);
            candidates.push_back(m);
        }
        if (candidates.empty())
            return false;  // dead end: the ant is abandoned
        double total = 0.0;
        for (int m : candidates)
            total += (logWeight[m] = std::exp(logWeight[m] - maxLog));
        double r = rng_.uniform01() * total;
        int chosen = candidates.back();
        for (int m : candidates)
        {
            r -= logWeight[m];
            if (r <= 0.0)
            {
                chosen = m;
                break;
            }
        }
        Lattice::Coord next;
        lattice_.step(cu, moves[chosen], next);
        current = lattice_.index(next);
        visit(current);
        w.moves.push_back(chosen);
        w.nodes.push_back(current);
        w.length += moves[chosen].length;
    }
}

ompl::base::PlannerStatus bgonav::AntColony::solve(const ompl::base::PlannerTerminationCondition &ptc)
{
    checkValidity();
    if (!latticePlannerReady(*this, stateA_))
        return ompl::base::PlannerStatus::ABORT;
    if (!prepared_)
    {
        const ompl::base::PlannerStatus status = prepare(ptc);
        if (status != ompl::base::PlannerStatus::UNKNOWN)
            return status;
    }

    std::vector<Walk> arrived;
    Walk w;
    for (int it = 0; it < iterations_ && !ptc; ++it)
    {
        arrived.clear();
        for (int a = 0; a < ants_ && !ptc; ++a)
        {
            if (walk(w, ptc))
            {
                ++successfulAnts_;
                if (w.length < bestLength_)
                {
                    bestLength_ = w.length;
                    best_ = w;
                }
                arrived.push_back(w);
            }
            else if (!ptc)
                ++deadEnds_;
        }
        ++iteration_;  // evaporation of every edge, applied lazily in pheromone()
        for (const Walk &ant : arrived)
            for (std::size_t i = 0; i < ant.moves.size(); ++i)
            {
                const double tau = pheromone(ant.nodes[i], ant.moves[i]) + deposit_ / std::max(ant.length, 1e-12);
                trails_[ant.nodes[i] * lattice_.moves().size() + std::uint64_t(ant.moves[i])] = Trail{tau, iteration_};
            }
    }

    if (best_.nodes.empty())
    {
        OMPL_INFORM("%s: no ant reached the goal (%llu dead ends)", getName().c_str(),
                    static_cast<unsigned long long>(deadEnds_));
        return ompl::base::PlannerStatus::TIMEOUT;
    }
    publish(best_);
    OMPL_INFORM("%s: best path %g after %llu iterations, %llu ants arrived", getName().c_str(), bestLength_,
                static_cast<unsigned long long>(iteration_), static_cast<unsigned long long>(successfulAnts_));
    return ompl::base::PlannerStatus::EXACT_SOLUTION;
}

void bgonav::AntColony::publish(const Walk &w)
{
    auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
    for (std::uint64_t n : w.nodes)
    {
        lattice_.toState(lattice_.coord(n), stateA_);
        path->append(stateA_);
    }
    if (w.goalState >= 0)
        path->append(goal_.states()[w.goalState]);
    pdef_->addSolutionPath(path, false, 0.0, getName());
}

void bgonav::AntColony::freeDataStates() const
{
    for (auto *s : dataStates_)
        si_->freeState(s);
    dataStates_.clear();
}

void bgonav::AntColony::getPlannerData(ompl::base::PlannerData &data) const
{
    Planner::getPlannerData(data);
    data.properties["iterations INTEGER"] = std::to_string(iteration_);
    data.properties["successful ants INTEGER"] = std::to_string(successfulAnts_);
    data.properties["dead ends INTEGER"] = std::to_string(deadEnds_);
    data.properties["pheromone edges INTEGER"] = std::to_string(trails_.size());
    if (best_.nodes.empty())
        return;
    freeDataStates();
    std::vector<const ompl::base::State *> states;
    for (std::uint64_t n : best_.nodes)
    {
        ompl::base::State *s = si_->allocState();
        lattice_.toState(lattice_.coord(n), s);
        dataStates_.push_back(s);
        states.push_back(s);
    }
    if (best_.goalState >= 0)
        states.push_back(goal_.states()[best_.goalState]);
    data.addStartVertex(ompl::base::PlannerDataVertex(states.front()));
    for (std::size_t i = 1; i < states.size(); ++i)
        data.addEdge(ompl::base::PlannerDataVertex(states[i - 1]), ompl::base::PlannerDataVertex(states[i]));
    data.addGoalVertex(ompl::base::PlannerDataVertex(states.back()));
}
