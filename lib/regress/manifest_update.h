// `valvemap regress --update`: the manifest's expected values replaced by the measured ones, in
// the TOML text itself (each value spliced at its source range, so comments, order and layout
// survive), and the diff that says what changed. Only on explicit request: a regression run
// never changes its expectations by itself.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "regress/regression.h"

namespace valvemap::regress {

struct ManifestUpdate {
  std::string text;                  // the new manifest text
  std::vector<std::string> changes;  // "fit / C4: 9.5716e-05 m -> 9.61e-05 m (9.5716e-05 -> 9.61e-05)"
  // Expected zone files (kZoneIou) to rewrite: absolute path and the measured zone's outline.
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::string> skipped;  // cases not updated because a step failed (their messages)
};

// The expected value of every check of every case in `run` whose steps succeeded becomes the
// measured one (numbers written in the shortest form that reads back exactly). A check whose
// figure could not be read keeps its value and is listed in `skipped`.
ManifestUpdate UpdateExpectations(const Manifest& manifest, const RegressionResult& run);

// Byte offset in `text` of a 1-based line and 1-based column counted in UTF-8 characters;
// text.size() when past the end.
std::size_t ByteOffset(std::string_view text, SourcePosition position);

}  // namespace valvemap::regress
