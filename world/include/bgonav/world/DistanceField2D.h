#pragma once

#include <limits>
#include <string>
#include <vector>

#include "bgonav/world/ClearanceSource.h"
#include "bgonav/world/InputLimits.h"
#include "bgonav/world/World.h"

namespace bgonav
{
    /** \brief A precomputed 2D Euclidean distance field of a World's obstacles, for controllers that
        query clearance tens of thousands of times per control step.

        The samples sit at the centres of square cells of the given resolution that tile the bounds. Each
        sample holds the exact Euclidean distance to the union of the obstacle boxes (not to a rasterised
        copy of them): a separable transform whose first pass measures exact distances along rows and
        whose second pass takes the lower envelope of parabolas (Felzenszwalb & Huttenlocher) over the
        sample rows plus every box edge's y, which is where the nearest point of a box can lie.
        Lookups interpolate bilinearly; as the distance is 1-Lipschitz, the error is below
        resolution / sqrt(2) inside the sampled area. Points outside it are clamped to the border
        samples (adding at most the clamping offset). A world without obstacles gives +infinity.
        Building costs O((rows + box edges) * columns); lookups are a few nanoseconds. */
    class DistanceField2D : public ClearanceSource
    {
    public:
        /** \brief world must be 2D; resolution in metres, > 0 (std::invalid_argument otherwise). The field's
            samples (sampleCount()) must not exceed maxSamples: InputError("", "resolution", ...) naming the cost
            otherwise, before anything is allocated. */
        DistanceField2D(const World &world, double resolution, double maxSamples = InputLimits().maxCells);

        /** \brief Samples a field over `bounds` at `resolution` holds (columns x rows), in double so that a tiny
            resolution cannot wrap the count; "columns x rows" describes it for an error message. */
        static double sampleCount(const Bounds &bounds, double resolution, std::string *describe = nullptr);

        double distance(const Eigen::Vector3d &p) const override
        {
            if (empty_)
                return std::numeric_limits<double>::infinity();
            double fx = (p.x() - origin_.x()) * inverseResolution_;
            double fy = (p.y() - origin_.y()) * inverseResolution_;
            fx = fx < 0.0 ? 0.0 : (fx > width_ - 1 ? width_ - 1 : fx);
            fy = fy < 0.0 ? 0.0 : (fy > height_ - 1 ? height_ - 1 : fy);
            const int i = fx >= width_ - 1 ? width_ - 2 : int(fx);
            const int j = fy >= height_ - 1 ? height_ - 2 : int(fy);
            const double tx = fx - i, ty = fy - j;
            const float *row0 = values_.data() + std::size_t(j) * width_ + i;
            const float *row1 = row0 + width_;
            const double bottom = row0[0] + tx * (row0[1] - row0[0]);
            const double top = row1[0] + tx * (row1[1] - row1[0]);
            return bottom + ty * (top - bottom);
        }

        double resolution() const { return resolution_; }
        int width() const { return width_; }
        int height() const { return height_; }
        /** \brief Position of sample (i, j) (the centre of that cell). */
        Eigen::Vector2d samplePosition(int i, int j) const { return origin_ + resolution_ * Eigen::Vector2d(i, j); }
        /** \brief The stored exact distance at sample (i, j). */
        double sample(int i, int j) const { return values_[std::size_t(j) * width_ + i]; }

    private:
        double resolution_;
        double inverseResolution_;
        Eigen::Vector2d origin_;  ///< position of sample (0, 0)
        int width_{0};
        int height_{0};
        bool empty_{false};
        std::vector<float> values_;
    };
}  // namespace bgonav
