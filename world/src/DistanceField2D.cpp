#include "bgonav/world/DistanceField2D.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace bgonav
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();

        struct Interval
        {
            double lo, hi;
        };

        /** \brief Sorts and merges closed intervals into disjoint ones. */
        void normalise(std::vector<Interval> &intervals)
        {
            std::sort(intervals.begin(), intervals.end(), [](const Interval &a, const Interval &b) { return a.lo < b.lo; });
            std::size_t out = 0;
            for (const Interval &iv : intervals)
            {
                if (out > 0 && iv.lo <= intervals[out - 1].hi)
                    intervals[out - 1].hi = std::max(intervals[out - 1].hi, iv.hi);
                else
                    intervals[out++] = iv;
            }
            intervals.resize(out);
        }

        /** \brief The horizontal lines y = c on which the field's second pass looks for nearest points:
            every sample row and every box edge. Lines with the same set of crossing boxes share one
            list of (merged) x-intervals. */
        struct CandidateRows
        {
            std::vector<double> y;                        // ascending, distinct
            std::vector<int> intervalSet;                 // per row, index into sets
            std::vector<std::vector<Interval>> sets;      // merged x-intervals
            std::vector<int> sampleRow;                   // candidate index of each sample row
        };

        CandidateRows buildCandidateRows(const std::vector<Box> &boxes, double firstSampleY, double resolution,
                                         int height)
        {
            // Distinct edge values e_0 < ... < e_{m-1}. Set 2k holds the boxes crossing the line y = e_k,
            // set 2k+1 those covering the open band (e_k, e_{k+1}); boxes are closed, so a line on an edge
            // sees the boxes on both sides of it.
            std::vector<double> edges;
            edges.reserve(2 * boxes.size());
            for (const Box &b : boxes)
            {
                edges.push_back(b.min.y());
                edges.push_back(b.max.y());
            }
            std::sort(edges.begin(), edges.end());
            edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
            const auto edgeIndex = [&](double v) {
                return int(std::lower_bound(edges.begin(), edges.end(), v) - edges.begin());
            };

            CandidateRows rows;
            rows.sets.resize(edges.empty() ? 1 : 2 * edges.size() - 1);
            for (const Box &b : boxes)
            {
                const int lo = edgeIndex(b.min.y()), hi = edgeIndex(b.max.y());
                for (int set = 2 * lo; set <= 2 * hi; ++set)
                    rows.sets[set].push_back({b.min.x(), b.max.x()});
            }
            for (auto &set : rows.sets)
                normalise(set);
            rows.sets.emplace_back();  // the empty set, for lines outside every edge
            const int emptySet = int(rows.sets.size()) - 1;

            auto setOfLine = [&](double y) {
                const auto it = std::lower_bound(edges.begin(), edges.end(), y);
                const int k = int(it - edges.begin());
                if (it != edges.end() && *it == y)
                    return 2 * k;
                if (k == 0 || it == edges.end())
                    return emptySet;
                return 2 * (k - 1) + 1;
            };

            std::vector<double> all = edges;
            for (int j = 0; j < height; ++j)
                all.push_back(firstSampleY + j * resolution);
            std::sort(all.begin(), all.end());
            all.erase(std::unique(all.begin(), all.end()), all.end());
            rows.y = all;
            rows.intervalSet.reserve(all.size());
            for (double y : all)
                rows.intervalSet.push_back(setOfLine(y));
            rows.sampleRow.resize(height);
            for (int j = 0; j < height; ++j)
                rows.sampleRow[j] = int(std::lower_bound(all.begin(), all.end(), firstSampleY + j * resolution) -
                                        all.begin());
            return rows;
        }

        /** \brief Squared distance along x from each x to the nearest of the disjoint sorted intervals. */
        void squaredRowDistances(const std::vector<Interval> &intervals, const double *xs, int count, double *out,
                                 std::ptrdiff_t stride)
        {
            if (intervals.empty())
            {
                for (int i = 0; i < count; ++i)
                    out[i * stride] = kInfinity;
                return;
            }
            std::size_t next = std::lower_bound(intervals.begin(), intervals.end(), xs[0],
                                                [](const Interval &iv, double x) { return iv.hi < x; }) -
                               intervals.begin();
            for (int i = 0; i < count; ++i)
            {
                const double x = xs[i];
                while (next < intervals.size() && intervals[next].hi < x)
                    ++next;
                double d;
                if (next < intervals.size() && intervals[next].lo <= x)
                    d = 0.0;
                else
                {
                    const double right = next < intervals.size() ? intervals[next].lo - x : kInfinity;
                    const double left = next > 0 ? x - intervals[next - 1].hi : kInfinity;
                    d = std::min(left, right);
                }
                out[i * stride] = d * d;
            }
        }

        /** \brief Lower envelope of the parabolas (y - q_k)^2 + f_k (Felzenszwalb & Huttenlocher, with
            arbitrary sorted q_k), evaluated at the ascending points ys. Infinite f_k are skipped. */
        class LowerEnvelope
        {
        public:
            void evaluate(const std::vector<double> &q, const double *f, const std::vector<double> &ys, double *out)
            {
                vertex_.clear();
                boundary_.clear();
                for (std::size_t k = 0; k < q.size(); ++k)
                {
                    if (!(f[k] < kInfinity))
                        continue;
                    double s = -kInfinity;
                    while (!vertex_.empty())
                    {
                        const std::size_t v = vertex_.back();
                        s = ((f[k] + q[k] * q[k]) - (f[v] + q[v] * q[v])) / (2.0 * (q[k] - q[v]));
                        if (s > boundary_.back())
                            break;
                        vertex_.pop_back();
                        boundary_.pop_back();
                        s = -kInfinity;
                    }
                    vertex_.push_back(k);
                    boundary_.push_back(s);
                }
                if (vertex_.empty())
                {
                    std::fill(out, out + ys.size(), kInfinity);
                    return;
                }
                std::size_t n = 0;
                for (std::size_t j = 0; j < ys.size(); ++j)
                {
                    while (n + 1 < vertex_.size() && boundary_[n + 1] < ys[j])
                        ++n;
                    const double dy = ys[j] - q[vertex_[n]];
                    out[j] = dy * dy + f[vertex_[n]];
                }
            }

        private:
            std::vector<std::size_t> vertex_;
            std::vector<double> boundary_;  // boundary_[n]: where parabola vertex_[n] starts to be lowest
        };
    }  // namespace

    double DistanceField2D::sampleCount(const Bounds &bounds, double resolution, std::string *describe)
    {
        const double columns = std::max(2.0, std::ceil(bounds.size().x() / resolution - 1e-9));
        const double rows = std::max(2.0, std::ceil(bounds.size().y() / resolution - 1e-9));
        if (describe)
            *describe = formatCount(columns) + " x " + formatCount(rows) + " samples";
        return columns * rows;
    }

    DistanceField2D::DistanceField2D(const World &world, double resolution, double maxSamples)
      : resolution_(resolution), inverseResolution_(1.0 / resolution)
    {
        if (world.dimension() != 2)
            throw std::invalid_argument("DistanceField2D needs a 2D world");
        if (!(resolution > 0.0) || !std::isfinite(resolution))
            throw std::invalid_argument("DistanceField2D: resolution must be a positive number of metres");
        const Bounds &bounds = world.bounds();
        std::string samples;
        const double count = sampleCount(bounds, resolution, &samples);
        requireWithinLimit("", "resolution", samples, count, maxSamples, "max_cells");
        width_ = std::max(2, int(std::ceil(bounds.size().x() / resolution - 1e-9)));
        height_ = std::max(2, int(std::ceil(bounds.size().y() / resolution - 1e-9)));
        origin_ = bounds.min.head<2>() + Eigen::Vector2d::Constant(0.5 * resolution);
        values_.assign(std::size_t(width_) * height_, std::numeric_limits<float>::infinity());
        const std::vector<Box> &boxes = world.obstacles();
        empty_ = boxes.empty();
        if (empty_)
            return;

        const CandidateRows rows = buildCandidateRows(boxes, origin_.y(), resolution_, height_);
        const std::size_t candidateCount = rows.y.size();
        std::vector<double> xs(width_), ys(height_);
        for (int i = 0; i < width_; ++i)
            xs[i] = origin_.x() + i * resolution_;
        for (int j = 0; j < height_; ++j)
            ys[j] = rows.y[rows.sampleRow[j]];

        // Columns are processed in strips so that the first pass's table stays small on big maps.
        constexpr int kStrip = 64;
        std::vector<double> rowPass(candidateCount * kStrip);  // [column in strip][candidate]
        std::vector<double> column(height_);
        LowerEnvelope envelope;
        for (int c0 = 0; c0 < width_; c0 += kStrip)
        {
            const int count = std::min(kStrip, width_ - c0);
            for (std::size_t k = 0; k < candidateCount; ++k)
                squaredRowDistances(rows.sets[rows.intervalSet[k]], xs.data() + c0, count, rowPass.data() + k,
                                    std::ptrdiff_t(candidateCount));
            for (int c = 0; c < count; ++c)
            {
                envelope.evaluate(rows.y, rowPass.data() + std::size_t(c) * candidateCount, ys, column.data());
                for (int j = 0; j < height_; ++j)
                    values_[std::size_t(j) * width_ + c0 + c] = float(std::sqrt(column[j]));
            }
        }
    }
}  // namespace bgonav
