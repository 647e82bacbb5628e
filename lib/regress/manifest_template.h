// Expanding a manifest's [[template]]s (manifest.h, Template) into cases: one case per match of
// the template's for_each glob, in sorted (byte) order of the matches, after the manifest's own
// cases, so that the same files always give the same cases in the same order.
#pragma once

#include <string>

#include "base/error.h"
#include "regress/manifest.h"

namespace valvemap::regress {

// Appends the templates' cases to manifest.cases and clears manifest.templates. {data} in
// for_each is `data_dir` (absolute). Bad input at the template's place in the manifest when a
// for_each matches nothing (`data/fleet.toml:3:1: for_each "{data}/valves/*/" matches nothing
// in /lot`), when an expanded name is not a case name, or when it names a case twice.
Expected<void> ExpandTemplates(Manifest& manifest, const std::string& data_dir);

}  // namespace valvemap::regress
