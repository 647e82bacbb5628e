// Where the tools (valvemap, sysid, valvesim) are: beside the running executable, the layout of
// both the build tree (build/apps/) and an installation (bin/).
#pragma once

#include <string>

namespace valvemap::pipeline {

// The directory of the running executable (/proc/self/exe); empty when it cannot be read.
std::string ToolsDirectory();

}  // namespace valvemap::pipeline
