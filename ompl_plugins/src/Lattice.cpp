#include "bgonav/ompl_plugins/Lattice.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <ompl/base/spaces/RealVectorStateSpace.h>

bgonav::Lattice::Lattice(const ompl::base::RealVectorBounds &bounds, const std::vector<double> &anchor,
                         double resolution)
  : dimension_(static_cast<unsigned int>(anchor.size())), resolution_(resolution), anchor_(anchor)
{
    if (dimension_ != 2 && dimension_ != 3)
        throw std::invalid_argument("Lattice: dimension must be 2 or 3, got " + std::to_string(dimension_));
    if (bounds.low.size() != dimension_ || bounds.high.size() != dimension_)
        throw std::invalid_argument("Lattice: bounds and anchor have different dimensions");
    if (!std::isfinite(resolution) || resolution <= 0.0)
        throw std::invalid_argument("Lattice: resolution must be positive and finite");

    long double total = 1.0L;
    for (unsigned int i = 0; i < dimension_; ++i)
    {
        const double a = anchor[i];
        if (!(a >= bounds.low[i] && a <= bounds.high[i]))
            throw std::invalid_argument("Lattice: anchor lies outside the bounds on axis " + std::to_string(i));
        const long double below = std::floor((static_cast<long double>(a) - bounds.low[i]) / resolution);
        const long double above = std::floor((static_cast<long double>(bounds.high[i]) - a) / resolution);
        total *= (below + above + 1.0L);
        if (total > static_cast<long double>(maxNodeCount))
            throw std::invalid_argument("Lattice: resolution too fine for the bounds (too many nodes)");
        std::int64_t nBelow = static_cast<std::int64_t>(below);
        std::int64_t nAbove = static_cast<std::int64_t>(above);
        // Rounding can put the outermost node a hair outside the bounds; drop it then.
        while (nBelow > 0 && a - double(nBelow) * resolution < bounds.low[i])
            --nBelow;
        while (nAbove > 0 && a + double(nAbove) * resolution > bounds.high[i])
            --nAbove;
        anchorCoord_[i] = nBelow;
        count_[i] = std::uint64_t(nBelow + nAbove + 1);
    }
    nodeCount_ = count_[0] * count_[1] * count_[2];

    // Moves: every step in {-1,0,1}^d except zero; corners are the non-empty proper sub-steps.
    const int zRange = dimension_ == 3 ? 1 : 0;
    for (int dz = -zRange; dz <= zRange; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
            {
                if (dx == 0 && dy == 0 && dz == 0)
                    continue;
                Move m;
                m.step = {{dx, dy, dz}};
                const int nonZero = (dx != 0) + (dy != 0) + (dz != 0);
                m.length = resolution_ * std::sqrt(double(nonZero));
                moves_.push_back(m);
            }
    for (auto &m : moves_)
    {
        for (int j = 0; j < int(moves_.size()); ++j)
        {
            const auto &s = moves_[j].step;
            bool subset = true;
            bool proper = false;
            for (int i = 0; i < 3; ++i)
            {
                if (s[i] != 0 && s[i] != m.step[i])
                    subset = false;
                if (s[i] == 0 && m.step[i] != 0)
                    proper = true;
            }
            if (subset && proper)
                m.corners.push_back(j);
        }
    }
}

bool bgonav::Lattice::supports(const ompl::base::StateSpace &space)
{
    return space.getType() == ompl::base::STATE_SPACE_REAL_VECTOR &&
           (space.getDimension() == 2 || space.getDimension() == 3);
}

double bgonav::Lattice::autoResolution(const ompl::base::RealVectorBounds &bounds)
{
    double longest = 0.0;
    for (std::size_t i = 0; i < bounds.low.size(); ++i)
        longest = std::max(longest, bounds.high[i] - bounds.low[i]);
    return longest > 0.0 ? longest / 100.0 : 1.0;
}

bgonav::Lattice::Coord bgonav::Lattice::coord(std::uint64_t index) const
{
    Coord c{{0, 0, 0}};
    c[0] = std::int64_t(index % count_[0]);
    index /= count_[0];
    c[1] = std::int64_t(index % count_[1]);
    c[2] = std::int64_t(index / count_[1]);
    return c;
}

void bgonav::Lattice::toState(const Coord &c, ompl::base::State *state) const
{
    auto *values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    for (unsigned int i = 0; i < dimension_; ++i)
        values[i] = position(c, i);
}
