#include "regress/shard.h"

#include <charconv>

namespace valvemap::regress {

Expected<Shard> ParseShard(std::string_view text) {
  const auto fail = [&] {
    return UsageError("--shard: expected I/N with 0 <= I < N (I 0-based), got \"" + std::string(text) + "\"");
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) return fail();
  Shard shard;
  const std::string_view i = text.substr(0, slash);
  const std::string_view n = text.substr(slash + 1);
  const auto ri = std::from_chars(i.data(), i.data() + i.size(), shard.index);
  const auto rn = std::from_chars(n.data(), n.data() + n.size(), shard.count);
  if (i.empty() || n.empty() || ri.ec != std::errc() || ri.ptr != i.data() + i.size() || rn.ec != std::errc() ||
      rn.ptr != n.data() + n.size() || shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    return fail();
  }
  return shard;
}

std::uint64_t NameHash(std::string_view name) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : name) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  return hash;
}

bool InShard(std::string_view name, const Shard& shard) {
  return NameHash(name) % static_cast<std::uint64_t>(shard.count) == static_cast<std::uint64_t>(shard.index);
}

}  // namespace valvemap::regress
