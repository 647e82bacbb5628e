#include "base/parallel_chunks.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace valvemap {

unsigned DefaultThreads() { return std::clamp(std::thread::hardware_concurrency(), 1u, 2u); }

void RunChunks(std::size_t chunks, unsigned threads, const std::function<void(std::size_t chunk)>& work) {
  const std::size_t used = std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(chunks, 1));
  auto share = [&](std::size_t t) {
    const ChunkRange range = ChunkOf(chunks, used, t);
    for (std::size_t c = range.begin; c < range.end; ++c) work(c);
  };
  {
    std::vector<std::jthread> helpers;
    for (std::size_t t = 1; t < used; ++t) helpers.emplace_back(share, t);
    share(0);
  }  // the helpers join here
}

ChunkRange ChunkOf(std::size_t items, std::size_t chunks, std::size_t chunk) {
  return {items * chunk / chunks, items * (chunk + 1) / chunks};
}

}  // namespace valvemap
