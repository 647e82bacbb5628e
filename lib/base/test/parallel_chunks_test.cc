#include "base/parallel_chunks.h"

#include <gtest/gtest.h>

#include <numeric>
#include <thread>
#include <vector>

namespace valvemap {
namespace {

// The chunks tile [0, items) in order, with sizes that differ by at most one.
TEST(ParallelChunksTest, ChunksTileTheItemsInOrder) {
  std::size_t next = 0;
  for (std::size_t c = 0; c < 8; ++c) {
    const ChunkRange range = ChunkOf(1003, 8, c);
    EXPECT_EQ(range.begin, next);
    EXPECT_TRUE(range.end - range.begin == 125 || range.end - range.begin == 126) << c;
    next = range.end;
  }
  EXPECT_EQ(next, 1003u);
  EXPECT_EQ(ChunkOf(3, 8, 0).end, 0u);  // more chunks than items: empty ones first
  EXPECT_EQ(ChunkOf(3, 8, 7).end, 3u);
}

// Every chunk runs exactly once, whatever the thread count (more threads than chunks included),
// and a chunk sum added in chunk order equals the serial sum of 1..n exactly.
TEST(ParallelChunksTest, EveryChunkRunsOnceOnAnyThreadCount) {
  const unsigned most = std::max(3u, std::thread::hardware_concurrency());
  for (unsigned threads = 1; threads <= most + 1; ++threads) {
    std::vector<int> runs(8, 0);
    std::vector<long> sums(8, 0);
    RunChunks(8, threads, [&](std::size_t c) {
      ++runs[c];
      const ChunkRange range = ChunkOf(1000, 8, c);
      for (std::size_t i = range.begin; i < range.end; ++i) sums[c] += static_cast<long>(i + 1);
    });
    EXPECT_EQ(runs, std::vector<int>(8, 1)) << threads;
    EXPECT_EQ(std::accumulate(sums.begin(), sums.end(), 0L), 500500L) << threads;
  }
}

TEST(ParallelChunksTest, DefaultIsOneOrTwoThreads) {
  const unsigned threads = DefaultThreads();
  EXPECT_GE(threads, 1u);
  EXPECT_LE(threads, 2u);
  if (std::thread::hardware_concurrency() >= 2) {
    EXPECT_EQ(threads, 2u);
  }
}

}  // namespace
}  // namespace valvemap
