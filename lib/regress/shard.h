// `--shard I/N`: a deterministic partition of a manifest's cases, so a batch engine can spread
// them over machines (Slurm array jobs, Kubernetes indexed jobs, GNU parallel; docs/fleet.md).
// I is 0-based (0 <= I < N), as Kubernetes' JOB_COMPLETION_INDEX and `sbatch --array=0-(N-1)`.
// A case belongs to shard FNV-1a-64(name) mod N: it depends on the case's name only, so adding,
// removing or reordering other cases never moves it to another shard (a shard may be empty).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "base/error.h"

namespace valvemap::regress {

struct Shard {
  int index = 0;  // I, 0-based
  int count = 1;  // N >= 1
};

// Parses "I/N" (kUsage error: "--shard: expected I/N with 0 <= I < N, got ...").
Expected<Shard> ParseShard(std::string_view text);

// 64-bit FNV-1a of the bytes of `name` (offset basis 14695981039346656037, prime 1099511628211).
std::uint64_t NameHash(std::string_view name);

// True when the case named `name` belongs to `shard`.
bool InShard(std::string_view name, const Shard& shard);

}  // namespace valvemap::regress
