#pragma once
// Memory for what the step loop touches: component objects, node data, multiport node lists.
//
// Why: allocated from the general heap, these small objects lie scattered between cold data
// (names, specs, strings) over many pages. On CPUs whose L1 way predictor hashes the upper
// virtual-address bits (AMD Zen), two hot lines of the same set on different pages can then
// collide and evict each other on every step; with address-space randomisation this made the
// same run up to 2x slower in some processes. Allocated from a few contiguous chunks, the hot
// set spans few consecutive pages and the step time is the same from run to run.

#include <cstddef>
#include <new>
#include <vector>

namespace koppla::tlm::hot {

// Thread-safe. Memory is 16-byte aligned; a chunk (the current one too) is returned to the system
// when its last allocation is freed, so nothing is held once every object is gone.
void* allocate(std::size_t bytes);
void deallocate(void* p) noexcept;

template <class T>
struct Allocator {
    using value_type = T;
    Allocator() = default;
    template <class U>
    Allocator(const Allocator<U>&) noexcept {}
    T* allocate(std::size_t n) {
        static_assert(alignof(T) <= 16);
        return static_cast<T*>(hot::allocate(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t) noexcept { hot::deallocate(p); }
    template <class U>
    bool operator==(const Allocator<U>&) const noexcept { return true; }
};

} // namespace koppla::tlm::hot

namespace koppla::tlm {
// A vector for state the step loop touches (buffers, lists), kept in hot memory.
template <class T>
using HotVector = std::vector<T, hot::Allocator<T>>;
} // namespace koppla::tlm
