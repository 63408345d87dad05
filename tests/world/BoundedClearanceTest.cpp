#include <gtest/gtest.h>

#include <limits>

#include "bgonav/world/BoundedClearance.h"

namespace
{
    /** No obstacles at all: the bounds are the only walls. */
    class Open : public bgonav::ClearanceSource
    {
    public:
        double distance(const Eigen::Vector3d &) const override { return std::numeric_limits<double>::infinity(); }
    };
}  // namespace

TEST(BoundedClearance, TheGrownEdgeIsAWallAndBeyondItTheDepthIsNegative)
{
    const Open open;
    const bgonav::BoundedClearance bounded(open, {0.0, 0.0}, {10.0, 8.0}, 0.5);
    // Inside: the distance to the nearest grown edge (x = 10.5 here).
    EXPECT_NEAR(bounded.distance({9.0, 4.0, 0.0}), 1.5, 1e-12);
    EXPECT_NEAR(bounded.distance({10.5, 4.0, 0.0}), 0.0, 1e-12);
    // Beyond the grown edge: minus the depth, so a point farther out is farther from free space.
    EXPECT_NEAR(bounded.distance({10.7, 4.0, 0.0}), -0.2, 1e-12);
    EXPECT_NEAR(bounded.distance({4.0, -1.0, 0.0}), -0.5, 1e-12);
    EXPECT_LT(bounded.distance({11.0, 4.0, 0.0}), bounded.distance({10.8, 4.0, 0.0}));
}
