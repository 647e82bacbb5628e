// Deterministic work sharing for the O(N) passes over large inputs: the input is cut into a
// number of contiguous chunks that depends on the input only (never on the thread count); each
// chunk writes its own result, and the caller combines the results in chunk order on one
// thread. So the answer is the same, bit for bit, on 1, 2 or any number of threads.
#pragma once

#include <cstddef>
#include <functional>

namespace valvemap {

// Threads for a pass by default: the hardware's, at most 2 (the tools run beside one another
// on shared machines; 2 already halves the passes that pay), at least 1.
unsigned DefaultThreads();

// work(chunk) for every chunk in [0, chunks), on min(threads, chunks) threads, the calling one
// among them, each taking the next chunk not yet taken (a thread that loses its core to another
// process leaves its chunks to the others). Returns when every chunk is done. `work` must
// touch only its chunk's own data, or guard what it shares (valvemap regress's progress lines).
void RunChunks(std::size_t chunks, unsigned threads, const std::function<void(std::size_t chunk)>& work);

// The half-open range [begin, end) of chunk `chunk` of `chunks` over `items` items: contiguous,
// in order, sizes differing by at most one.
struct ChunkRange {
  std::size_t begin = 0, end = 0;
};
ChunkRange ChunkOf(std::size_t items, std::size_t chunks, std::size_t chunk);

}  // namespace valvemap
