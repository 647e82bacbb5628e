// valvemap-read FILE NAME: the child process the tools read MAT and HDF5 recordings through
// (lib/log/isolated_reader.h). Not for use by hand: it replies in a binary protocol on stdout.
#include <cstdio>

#include "log/binary_signals.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr,
                 "usage: valvemap-read FILE NAME (the tools' MAT and HDF5 reading process; it replies "
                 "in a binary protocol on stdout)\n");
    return 2;
  }
  valvemap::ReplyWithBinarySignals(argv[1], argv[2]);
}
