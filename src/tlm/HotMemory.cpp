#include "tlm/HotMemory.hpp"

#include <cstdint>
#include <cstdlib>
#include <mutex>

namespace koppla::tlm::hot {

namespace {

constexpr std::size_t kChunkBytes = std::size_t(1) << 18; // 256 KiB
constexpr std::size_t kHeader = 16;                       // each block: its chunk, then data

struct Chunk {
    std::size_t used;
    std::size_t live;
};

std::mutex gMutex;
Chunk* gCurrent = nullptr;

Chunk* newChunk(std::size_t bytes) {
    const std::size_t size = bytes > kChunkBytes ? bytes : kChunkBytes;
    void* memory = std::aligned_alloc(4096, (size + 4095) / 4096 * 4096);
    if (!memory) throw std::bad_alloc();
    auto* chunk = static_cast<Chunk*>(memory);
    chunk->used = 64; // the chunk header gets its own cache line
    chunk->live = 0;
    return chunk;
}

} // namespace

void* allocate(std::size_t bytes) {
    const std::size_t need = (kHeader + bytes + 15) / 16 * 16;
    std::lock_guard lock(gMutex);
    if (!gCurrent || gCurrent->used + need > kChunkBytes) {
        Chunk* old = gCurrent;
        gCurrent = newChunk(need + 64);
        if (old && old->live == 0) std::free(old);
    }
    Chunk* chunk = gCurrent;
    auto* block = reinterpret_cast<std::byte*>(chunk) + chunk->used;
    chunk->used += need;
    ++chunk->live;
    *reinterpret_cast<Chunk**>(block) = chunk;
    return block + kHeader;
}

void deallocate(void* p) noexcept {
    if (!p) return;
    auto* block = static_cast<std::byte*>(p) - kHeader;
    Chunk* chunk = *reinterpret_cast<Chunk**>(block);
    std::lock_guard lock(gMutex);
    if (--chunk->live == 0) {
        // Every chunk goes back when its last block does, the current one too: a library that
        // holds this allocator (an exported FMU's runtime) may be unloaded next, and a chunk
        // kept for reuse would then be lost with the pointer to it (256 KiB per load).
        if (chunk == gCurrent) gCurrent = nullptr;
        std::free(chunk);
    }
}

} // namespace koppla::tlm::hot
