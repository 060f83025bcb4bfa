#pragma once
/// @file
/// Replaces the global operator new of the test executable that includes this header (include it
/// in exactly one file of an executable) and counts every call, so tests can check that per-step
/// code does not touch the heap: take getNumAllocations() before and after the code under test.

#include <atomic>
#include <cstdlib>
#include <new>

namespace shellmuscle::test {
inline std::atomic<long> g_numAllocations{0};

/// Calls of the global operator new since the program started.
inline long getNumAllocations() {
    return g_numAllocations.load();
}
}  // namespace shellmuscle::test

void* operator new(std::size_t size) {
    ++shellmuscle::test::g_numAllocations;
    if (void* p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
