// The child process of isolated_reader_test: `isolated_child WHAT` behaves as a reading process
// that replies with a table (table), its own error (usage-error), is killed (kill), never
// answers (hang) or asks for 8 GiB (huge), through ReplyToParent as valvemap-read does.
#include <unistd.h>

#include <csignal>
#include <string>
#include <vector>

#include "log/isolated_reader.h"

namespace valvemap {
namespace {

Expected<SignalTable> Behave(const std::string& what, std::vector<std::string>* warnings) {
  if (what == "table") {
    warnings->push_back("file: variable 'c' (a 1x2 cell array) not used");
    SignalTable table;
    table.signals = {{"spool [mm]", "", "log.signals(1).values", {0.0, 0.125, -1e-300, 1e300}},
                     {"q", "L/min", "q", {1.0, 2.0, 3.0, 4.0}}};
    table.texts = {{"supply_pressure", "6.89 MPa"}, {"rig", ""}};
    return table;
  }
  if (what == "usage-error") return UsageError("bad --unit");
  if (what == "kill") std::raise(SIGKILL);
  if (what == "hang") ::pause();
  if (what == "huge") {
    std::vector<double> huge(std::size_t{1} << 30);  // 8 GiB
    SignalTable out;
    out.signals.push_back({"x", "", "x", {huge[1]}});
    return out;
  }
  return BadInput("isolated_child: unknown behaviour " + what);
}

}  // namespace
}  // namespace valvemap

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  const std::string what = argv[1];
  valvemap::ReplyToParent([&](std::vector<std::string>* warnings) { return valvemap::Behave(what, warnings); },
                          std::stoul(argv[2]), "file: cannot be read as HDF5");
}
