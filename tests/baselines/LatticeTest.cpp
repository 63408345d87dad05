// Lattice geometry: anchoring, bounds, move sets and the corner lists that forbid corner cutting.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "bgonav/ompl_plugins/Lattice.h"

namespace
{
    ompl::base::RealVectorBounds box(unsigned int dim, double lo, double hi)
    {
        ompl::base::RealVectorBounds b(dim);
        b.setLow(lo);
        b.setHigh(hi);
        return b;
    }
}  // namespace

TEST(Lattice, AnchorIsANodeAndBoundsAreRespected)
{
    const bgonav::Lattice l(box(2, 0.0, 10.0), {3.3, 0.7}, 2.0);
    // x: 3.3 - 2 = 1.3 ... 9.3 -> nodes 1.3, 3.3, 5.3, 7.3, 9.3; y: 0.7 ... 8.7 -> 5 nodes
    EXPECT_EQ(l.nodeCount(), 25u);
    const auto a = l.anchorCoord();
    EXPECT_DOUBLE_EQ(l.position(a, 0), 3.3);
    EXPECT_DOUBLE_EQ(l.position(a, 1), 0.7);
    EXPECT_EQ(l.coord(l.index(a)), a);
    bgonav::Lattice::Coord c{{0, 0, 0}};
    EXPECT_NEAR(l.position(c, 0), 1.3, 1e-12);
    EXPECT_NEAR(l.position(c, 1), 0.7, 1e-12);
}

TEST(Lattice, MovesAndCorners2D)
{
    const bgonav::Lattice l(box(2, 0.0, 4.0), {2.0, 2.0}, 1.0);
    ASSERT_EQ(l.moves().size(), 8u);
    int diagonals = 0;
    for (const auto &m : l.moves())
    {
        const int nonZero = (m.step[0] != 0) + (m.step[1] != 0);
        EXPECT_NEAR(m.length, std::sqrt(double(nonZero)), 1e-12);
        EXPECT_EQ(m.corners.size(), nonZero == 2 ? 2u : 0u);
        diagonals += nonZero == 2;
        for (int c : m.corners)  // each corner is one of the two orthogonal components, same sign
        {
            const auto &s = l.moves()[c].step;
            EXPECT_EQ((s[0] != 0) + (s[1] != 0), 1);
            EXPECT_TRUE(s[0] == 0 || s[0] == m.step[0]);
            EXPECT_TRUE(s[1] == 0 || s[1] == m.step[1]);
        }
    }
    EXPECT_EQ(diagonals, 4);
}

TEST(Lattice, MovesAndCorners3D)
{
    const bgonav::Lattice l(box(3, 0.0, 4.0), {2.0, 2.0, 2.0}, 0.5);
    ASSERT_EQ(l.moves().size(), 26u);
    for (const auto &m : l.moves())
    {
        const int nonZero = (m.step[0] != 0) + (m.step[1] != 0) + (m.step[2] != 0);
        // 1 -> none, 2 -> the two axis moves, 3 -> three axis moves and three face diagonals
        EXPECT_EQ(m.corners.size(), nonZero == 1 ? 0u : (nonZero == 2 ? 2u : 6u));
        EXPECT_NEAR(m.length, 0.5 * std::sqrt(double(nonZero)), 1e-12);
    }
    EXPECT_EQ(l.nodeCount(), 9u * 9u * 9u);
}

TEST(Lattice, StepStaysInBounds)
{
    const bgonav::Lattice l(box(2, 0.0, 2.0), {0.0, 0.0}, 1.0);
    bgonav::Lattice::Coord out;
    int inside = 0;
    for (const auto &m : l.moves())
        inside += l.step(l.anchorCoord(), m, out);
    EXPECT_EQ(inside, 3);  // from the corner node only (1,0), (0,1), (1,1)
}

TEST(Lattice, RefusesBadInput)
{
    EXPECT_THROW(bgonav::Lattice(box(2, 0.0, 1.0), {0.5, 0.5}, 0.0), std::invalid_argument);
    EXPECT_THROW(bgonav::Lattice(box(2, 0.0, 1.0), {0.5, 0.5}, std::nan("")), std::invalid_argument);
    EXPECT_THROW(bgonav::Lattice(box(2, 0.0, 1.0), {1.5, 0.5}, 0.1), std::invalid_argument);
    EXPECT_THROW(bgonav::Lattice(box(1, 0.0, 1.0), {0.5}, 0.1), std::invalid_argument);
    EXPECT_THROW(bgonav::Lattice(box(3, 0.0, 1e9), {0.5, 0.5, 0.5}, 1e-3), std::invalid_argument);
}
