#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <iostream>  // OMPL 1.5.2's GNAT header uses std::cout without including it
#include <limits>
#include <utility>
#include <vector>

#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

namespace bgonav
{
    /** \brief Exact nearest neighbours under the Euclidean distance of a few coordinates per element (a
        RealVectorStateSpace's), fast for the small trees a tree planner grows before its first connection.

        Up to `gnatThreshold` elements the coordinates are kept contiguously and scanned: a query costs a few
        instructions per element, without the call through the std::function distance and the state space's
        virtual distance() that OMPL's structures make per element visited (benchmarks/nearest_neighbors_benchmark:
        among 128 planar states nearest() takes 119 ns against the GNAT's 550). Past the threshold every element
        moves into a NearestNeighborsGNATNoThreadSafety, whose cost grows far more slowly with the size, and every
        later query goes to it.

        The GNAT is built at construction, as if it served from the start: its pivot selector draws its seed from
        OMPL's seed sequence then, so a planner that switches to this structure keeps the random sequence it had
        with the GNAT and, seed for seed, grows the same trees (both structures are exact; only exact ties in
        distance can be broken differently).

        The distance function (setDistanceFunction) must be the Euclidean distance of the coordinates; it serves
        the GNAT and nothing else. */
    template <typename T>
    class EuclideanNearestNeighbors : public ompl::NearestNeighbors<T>
    {
    public:
        /** \brief The coordinates of an element: a pointer to `dimension` doubles. */
        using Coordinates = std::function<const double *(const T &)>;

        /** \brief Default hand-over size from the scan to the GNAT: the size up to which the scan is still
            faster (chosen with benchmarks/nearest_neighbors_benchmark; docs/design.md). */
        static constexpr std::size_t kDefaultGnatThreshold = 512;

        EuclideanNearestNeighbors(unsigned int dimension, Coordinates coordinates,
                                  std::size_t gnatThreshold = kDefaultGnatThreshold)
          : dimension_(dimension), coordinates_(std::move(coordinates)), gnatThreshold_(gnatThreshold)
        {
        }

        void setDistanceFunction(const typename ompl::NearestNeighbors<T>::DistanceFunction &distance) override
        {
            ompl::NearestNeighbors<T>::setDistanceFunction(distance);
            gnat_.setDistanceFunction(distance);
        }

        bool reportsSortedResults() const override { return true; }

        // The base's add(vector) adds one element at a time, through add(element) below.
        using ompl::NearestNeighbors<T>::add;

        void clear() override
        {
            elements_.clear();
            packed_.clear();
            gnat_.clear();
            inGnat_ = false;
        }

        void add(const T &element) override
        {
            if (inGnat_)
            {
                gnat_.add(element);
                return;
            }
            elements_.push_back(element);
            const double *c = coordinates_(element);
            packed_.insert(packed_.end(), c, c + dimension_);
            if (elements_.size() > gnatThreshold_)
                moveToGnat();
        }

        bool remove(const T &element) override
        {
            if (inGnat_)
                return gnat_.remove(element);
            const auto it = std::find(elements_.begin(), elements_.end(), element);
            if (it == elements_.end())
                return false;
            const auto i = static_cast<std::ptrdiff_t>(it - elements_.begin());
            elements_.erase(it);
            packed_.erase(packed_.begin() + i * dimension_, packed_.begin() + (i + 1) * dimension_);
            return true;
        }

        T nearest(const T &query) const override
        {
            if (inGnat_)
                return gnat_.nearest(query);
            if (elements_.empty())
                throw ompl::Exception("No elements found in nearest neighbors data structure");
            const double *q = coordinates_(query);
            switch (dimension_)
            {
                case 2:
                    return elements_[nearestIndex<2>(q)];
                case 3:
                    return elements_[nearestIndex<3>(q)];
                default:
                    return elements_[nearestIndex<0>(q)];
            }
        }

        void nearestK(const T &query, std::size_t k, std::vector<T> &neighbours) const override
        {
            if (inGnat_)
            {
                gnat_.nearestK(query, k, neighbours);
                return;
            }
            neighbours.clear();
            if (k == 0)
                return;
            const double *q = coordinates_(query);
            // The k best so far, sorted by squared distance; k is small (a graph's degree), so insertion wins.
            std::vector<std::pair<double, std::size_t>> best;
            best.reserve(k + 1);
            for (std::size_t i = 0; i < elements_.size(); ++i)
            {
                const double d = squaredDistance(packedAt(i), q);
                if (best.size() == k && !(d < best.back().first))
                    continue;
                auto at = std::upper_bound(best.begin(), best.end(), d,
                                           [](double v, const std::pair<double, std::size_t> &e) { return v < e.first; });
                best.insert(at, {d, i});
                if (best.size() > k)
                    best.pop_back();
            }
            for (const auto &[d, i] : best)
                neighbours.push_back(elements_[i]);
        }

        void nearestR(const T &query, double radius, std::vector<T> &neighbours) const override
        {
            if (inGnat_)
            {
                gnat_.nearestR(query, radius, neighbours);
                return;
            }
            neighbours.clear();
            const double *q = coordinates_(query);
            const double squaredRadius = radius * radius;
            std::vector<std::pair<double, std::size_t>> within;
            for (std::size_t i = 0; i < elements_.size(); ++i)
            {
                const double d = squaredDistance(packedAt(i), q);
                if (d <= squaredRadius)
                    within.emplace_back(d, i);
            }
            std::stable_sort(within.begin(), within.end(),
                             [](const auto &a, const auto &b) { return a.first < b.first; });
            for (const auto &[d, i] : within)
                neighbours.push_back(elements_[i]);
        }

        std::size_t size() const override { return inGnat_ ? gnat_.size() : elements_.size(); }

        void list(std::vector<T> &elements) const override
        {
            if (inGnat_)
                gnat_.list(elements);
            else
                elements = elements_;
        }

        /** \brief True once the elements live in the GNAT (the size passed the threshold). */
        bool usesGnat() const { return inGnat_; }

    private:
        /** Index of the first element at the smallest distance; D = 0: any dimension, fixed ones unrolled. The
            pointer steps through the packed coordinates: indexing them per element cost the 2D scan 25 %. */
        template <unsigned int D>
        std::size_t nearestIndex(const double *q) const
        {
            const unsigned int dim = D == 0 ? dimension_ : D;
            const double *p = packed_.data();
            std::size_t best = 0;
            double bestSquared = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0, n = elements_.size(); i < n; ++i, p += dim)
            {
                const double sum = squaredDistance<D>(p, q);
                if (sum < bestSquared)
                {
                    bestSquared = sum;
                    best = i;
                }
            }
            return best;
        }

        /** Squared distance of the packed coordinates at p to q; D as in nearestIndex. */
        template <unsigned int D = 0>
        double squaredDistance(const double *p, const double *q) const
        {
            const unsigned int dim = D == 0 ? dimension_ : D;
            double sum = 0.;
            for (unsigned int j = 0; j < dim; ++j)
            {
                const double d = p[j] - q[j];
                sum += d * d;
            }
            return sum;
        }

        const double *packedAt(std::size_t i) const { return packed_.data() + i * dimension_; }

        void moveToGnat()
        {
            gnat_.add(elements_);
            inGnat_ = true;
            elements_.clear();
            elements_.shrink_to_fit();
            packed_.clear();
            packed_.shrink_to_fit();
        }

        unsigned int dimension_;
        Coordinates coordinates_;
        std::size_t gnatThreshold_;
        std::vector<T> elements_;
        std::vector<double> packed_;
        ompl::NearestNeighborsGNATNoThreadSafety<T> gnat_;
        bool inGnat_{false};
    };
}  // namespace bgonav
