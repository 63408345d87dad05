#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace bgonav::harness
{
    /** \brief Calls task(i) for every i in [0, count) on `jobs` threads (at most count), each i exactly once, in
        no fixed order: tasks must be independent and write only their own results, which then do not depend on
        the number of jobs. The first exception a task throws is rethrown here after every thread has stopped. */
    inline void parallelFor(std::size_t count, int jobs, const std::function<void(std::size_t)> &task)
    {
        std::atomic<std::size_t> next{0};
        std::exception_ptr failure;
        std::mutex failureMutex;
        const auto worker = [&]() {
            for (std::size_t i = next++; i < count; i = next++)
            {
                try
                {
                    task(i);
                }
                catch (...)
                {
                    const std::lock_guard<std::mutex> lock(failureMutex);
                    if (!failure)
                        failure = std::current_exception();
                    next = count;
                }
            }
        };
        const std::size_t threads = std::min<std::size_t>(std::max(1, jobs), std::max<std::size_t>(count, 1));
        std::vector<std::thread> pool;
        for (std::size_t t = 1; t < threads; ++t)
            pool.emplace_back(worker);
        worker();
        for (std::thread &t : pool)
            t.join();
        if (failure)
            std::rethrow_exception(failure);
    }
}  // namespace bgonav::harness
