#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorBounds.h>

namespace bgonav
{
    /** \brief A regular lattice over a 2D or 3D RealVectorStateSpace, anchored at one point (the start
        state) so that point is a lattice node exactly.

        Node positions are anchor + k * resolution for integer k, restricted to the space bounds. Nodes are
        numbered densely (0 .. nodeCount()-1, x fastest), so a search can use arrays when the count is small
        and a hash map otherwise. Moves go to the 8 (2D) or 26 (3D) neighbours. A move with more than one
        non-zero component lists its "corner" moves: every move whose non-zero components are a proper
        subset of its own. Requiring the corner nodes to be valid forbids corner cutting (in 2D: a diagonal
        move needs both orthogonal neighbours valid). */
    class Lattice
    {
    public:
        /** \brief Offsets from the lowest node, one per axis (only the first dimension() are used). */
        using Coord = std::array<std::int64_t, 3>;

        struct Move
        {
            /** \brief Step in lattice units, each -1, 0 or 1. */
            std::array<int, 3> step{{0, 0, 0}};
            /** \brief Euclidean length in metres (resolution * sqrt(non-zero components)). */
            double length{0.0};
            /** \brief Indices (into moves()) of the moves whose end nodes must be valid for this one. */
            std::vector<int> corners;
        };

        /** \brief Largest node count this class accepts; finer lattices would overflow the numbering. */
        static constexpr std::uint64_t maxNodeCount = std::uint64_t(1) << 60;

        Lattice() = default;

        /** \brief Throws std::invalid_argument if the dimension is not 2 or 3, the resolution is not positive
            and finite, the anchor lies outside the bounds, or the lattice would have more than maxNodeCount
            nodes. */
        Lattice(const ompl::base::RealVectorBounds &bounds, const std::vector<double> &anchor, double resolution);

        /** \brief The space is a RealVectorStateSpace of dimension 2 or 3. */
        static bool supports(const ompl::base::StateSpace &space);

        /** \brief 1 % of the longest side of the bounds: 100 nodes along that side. */
        static double autoResolution(const ompl::base::RealVectorBounds &bounds);

        unsigned int dimension() const
        {
            return dimension_;
        }
        double resolution() const
        {
            return resolution_;
        }
        std::uint64_t nodeCount() const
        {
            return nodeCount_;
        }
        const std::vector<Move> &moves() const
        {
            return moves_;
        }
        /** \brief The node at the anchor. */
        const Coord &anchorCoord() const
        {
            return anchorCoord_;
        }

        std::uint64_t index(const Coord &c) const
        {
            return std::uint64_t(c[0]) + count_[0] * (std::uint64_t(c[1]) + count_[1] * std::uint64_t(c[2]));
        }
        Coord coord(std::uint64_t index) const;

        /** \brief The node reached from c by move m; false if it lies outside the bounds. */
        bool step(const Coord &c, const Move &m, Coord &out) const
        {
            for (unsigned int i = 0; i < dimension_; ++i)
            {
                out[i] = c[i] + m.step[i];
                if (out[i] < 0 || out[i] >= std::int64_t(count_[i]))
                    return false;
            }
            out[2] = dimension_ == 3 ? out[2] : 0;
            return true;
        }

        /** \brief Position of node c along one axis, in metres. */
        double position(const Coord &c, unsigned int axis) const
        {
            // Integer offset first, so that the anchor node reproduces the anchor exactly.
            return anchor_[axis] + double(c[axis] - anchorCoord_[axis]) * resolution_;
        }

        /** \brief Writes the position of node c into a RealVectorStateSpace state. */
        void toState(const Coord &c, ompl::base::State *state) const;

    private:
        unsigned int dimension_{0};
        double resolution_{0.0};
        std::vector<double> anchor_;
        Coord anchorCoord_{{0, 0, 0}};
        std::array<std::uint64_t, 3> count_{{1, 1, 1}};
        std::uint64_t nodeCount_{0};
        std::vector<Move> moves_;
    };
}  // namespace bgonav
