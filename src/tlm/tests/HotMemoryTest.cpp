// The hot-memory allocator: aligned, contiguous blocks, and nothing held once every block is
// freed (an exported FMU's runtime uses it and may be unloaded after each instance).

#include "tlm/HotMemory.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <malloc.h>
#include <vector>

namespace koppla::tlm {
namespace {

// Bytes the C heap has handed out: its arenas' and its mmapped blocks' (glibc's accounting).
std::size_t heapInUse() {
    const struct mallinfo2 m = mallinfo2();
    return m.uordblks + m.hblkhd;
}

TEST(HotMemory, BlocksAreAlignedAndFollowEachOther) {
    void* a = hot::allocate(24);
    void* b = hot::allocate(8);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a) % 16, 0u);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(b) % 16, 0u);
    // 24 bytes + the 16-byte header, rounded to 16: b starts 48 bytes after a.
    EXPECT_EQ(static_cast<std::byte*>(b) - static_cast<std::byte*>(a), 48);
    hot::deallocate(a);
    hot::deallocate(b);
}

TEST(HotMemory, NothingIsHeldOnceEveryBlockIsFreed) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer's allocator keeps no glibc accounting (LeakSanitizer checks "
                    "this in the sanitize preset)";
#endif
    std::vector<void*> blocks;
    blocks.reserve(5000);
    const auto round = [&] {
        for (int k = 0; k < 5000; ++k) blocks.push_back(hot::allocate(100)); // over two chunks
        const std::size_t held = heapInUse();
        for (void* p : blocks) hot::deallocate(p);
        blocks.clear();
        return held;
    };
    // A first round lets the allocator's own bookkeeping (its list of chunks) reach the size
    // it needs; other tests in the same process may have left it smaller. From then on a round
    // (an FMU instantiated and freed again) must end where it started.
    round();
    const std::size_t before = heapInUse();
    EXPECT_GT(round(), before + (std::size_t(1) << 18));
    EXPECT_EQ(heapInUse(), before);
    EXPECT_GT(round(), before + (std::size_t(1) << 18));
    EXPECT_EQ(heapInUse(), before);
}

} // namespace
} // namespace koppla::tlm
