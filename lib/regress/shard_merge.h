// `valvemap regress --merge`: the result documents of the shards of one run (--shard I/N -o
// shard_I.json, regress_report.h) combined into the document one run of the whole manifest
// gives: the same cases in manifest order, counts and shard 0/1.
//
// The shards must belong to one manifest and cover every case exactly once. Errors (bad input,
// exit 3), in the order they are looked for, e.g.
//   shard_2.json: from another manifest: SHA-256 3f2a0c1b9d8e of data/other.toml, not
//     9c1b77aa0e5f of data/fleet.toml (shard_0.json)
//   shard_2.json: data/fleet.toml expanded to other cases than in shard_0.json (another --data?)
//   shard_2.json: shard 2/3, not one of the 4 shards of shard_0.json
//   shard 1/4 given twice: shard_1.json and copy.json
//   missing shard 3/4 of data/fleet.toml      (missing shards 2/4, 3/4 of ... for several)
//   shard_1.json: shard 1/4 holds 3 of its 52 cases (was it run with --case?)
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/error.h"

namespace valvemap::regress {

struct ShardDocument {
  std::string path;  // names it in messages
  nlohmann::ordered_json document;
};

// The merged document (without provenance); `shards` in any order.
Expected<nlohmann::ordered_json> MergeShardDocuments(const std::vector<ShardDocument>& shards);

}  // namespace valvemap::regress
