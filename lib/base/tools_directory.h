// Where the tools (valvemap, sysid, valvesim, and valvemap-read, the recordings' reading
// process) are: beside the running executable, the layout of both the build tree (build/apps/)
// and an installation (bin/).
#pragma once

#include <string>

namespace valvemap {

// The directory of the running executable (/proc/self/exe); empty when it cannot be read.
std::string ToolsDirectory();

}  // namespace valvemap
