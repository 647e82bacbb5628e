#include "base/parallel_chunks.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace valvemap {

unsigned DefaultThreads() { return std::clamp(std::thread::hardware_concurrency(), 1u, 2u); }

void RunChunks(std::size_t chunks, unsigned threads, const std::function<void(std::size_t chunk)>& work) {
  const std::size_t used = std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(chunks, 1));
  std::atomic<std::size_t> next{0};
  auto share = [&] {
    for (std::size_t c = next++; c < chunks; c = next++) work(c);
  };
  {
    std::vector<std::jthread> helpers;
    for (std::size_t t = 1; t < used; ++t) helpers.emplace_back(share);
    share();
  }  // the helpers join here
}

ChunkRange ChunkOf(std::size_t items, std::size_t chunks, std::size_t chunk) {
  return {items * chunk / chunks, items * (chunk + 1) / chunks};
}

}  // namespace valvemap
