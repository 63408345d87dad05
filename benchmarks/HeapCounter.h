// Counts the bytes live on the C++ heap (every global operator new / delete of the program, OMPL's and FCL's
// included) and their peak, so a benchmark can report the memory one call allocated at its peak, exactly and
// independent of page granularity and of what the allocator already holds. Include in one file of a program only:
// it replaces the global allocation functions. Sizes are malloc_usable_size (what the allocator really hands out).
#pragma once

#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace bgonav::benchmark
{
    namespace heap
    {
        inline std::atomic<std::size_t> live{0};
        inline std::atomic<std::size_t> peak{0};

        inline void *track(void *p)
        {
            if (!p)
                throw std::bad_alloc();
            const std::size_t now = live.fetch_add(::malloc_usable_size(p), std::memory_order_relaxed) +
                                    ::malloc_usable_size(p);
            std::size_t seen = peak.load(std::memory_order_relaxed);
            while (now > seen && !peak.compare_exchange_weak(seen, now, std::memory_order_relaxed))
            {
            }
            return p;
        }

        inline void release(void *p) noexcept
        {
            if (!p)
                return;
            live.fetch_sub(::malloc_usable_size(p), std::memory_order_relaxed);
            std::free(p);
        }

        inline void *alignedAllocate(std::size_t size, std::align_val_t alignment)
        {
            const std::size_t a = std::max<std::size_t>(std::size_t(alignment), sizeof(void *));
            return track(std::aligned_alloc(a, (std::max<std::size_t>(size, 1) + a - 1) / a * a));
        }
    }  // namespace heap

    /** Bytes live now; resetHeapPeak() makes the peak start from here. */
    inline std::size_t heapLiveBytes() { return heap::live.load(); }
    inline std::size_t heapPeakBytes() { return heap::peak.load(); }
    inline void resetHeapPeak() { heap::peak.store(heap::live.load()); }
}  // namespace bgonav::benchmark

void *operator new(std::size_t size) { return bgonav::benchmark::heap::track(std::malloc(size ? size : 1)); }
void *operator new[](std::size_t size) { return bgonav::benchmark::heap::track(std::malloc(size ? size : 1)); }
void *operator new(std::size_t size, std::align_val_t a) { return bgonav::benchmark::heap::alignedAllocate(size, a); }
void *operator new[](std::size_t size, std::align_val_t a) { return bgonav::benchmark::heap::alignedAllocate(size, a); }
void operator delete(void *p) noexcept { bgonav::benchmark::heap::release(p); }
void operator delete[](void *p) noexcept { bgonav::benchmark::heap::release(p); }
void operator delete(void *p, std::size_t) noexcept { bgonav::benchmark::heap::release(p); }
void operator delete[](void *p, std::size_t) noexcept { bgonav::benchmark::heap::release(p); }
void operator delete(void *p, std::align_val_t) noexcept { bgonav::benchmark::heap::release(p); }
void operator delete[](void *p, std::align_val_t) noexcept { bgonav::benchmark::heap::release(p); }
void operator delete(void *p, std::size_t, std::align_val_t) noexcept { bgonav::benchmark::heap::release(p); }
void operator delete[](void *p, std::size_t, std::align_val_t) noexcept { bgonav::benchmark::heap::release(p); }
