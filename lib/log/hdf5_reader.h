// HDF5 recordings (not MAT v7.3: log/matlab_reader.h) as a table of signals (log/signal_table.h).
//
// The data group is the root, or while a group holds no dataset and one subgroup, that
// subgroup. In it, either
//   - 1-D numeric datasets (or N x 1), one signal each, named by the dataset, its unit from a
//     string attribute "units" (or "unit"); or
//   - a compound dataset (a table): one signal per numeric member, named by the member; a
//     "units" attribute, an array of strings, gives their units in member order.
// String attributes of the root and of the data group, and scalar string datasets, are metadata.
// Bad input, exact texts:
//   file: variable '/q': expected a real vector of 1441 values, got a 3x2 dataset
//   file: cannot be read as HDF5: truncated file: eof = 2048, sblock->base_addr = 0, stored_eof = 9512
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "log/signal_table.h"

namespace valvemap {

// Why the HDF5 file at `path` (a MAT v7.3 file too) cannot be opened ("truncated file: eof =
// 2048, ..."), or nothing when it can.
std::optional<std::string> Hdf5OpenFailure(const std::string& path);

// The number of objects in the file's root group, HDF5's own "#refs#"-style names apart.
std::size_t Hdf5RootObjectCount(const std::string& path);

// Reads the HDF5 file at `path`, naming it `source` in messages: the whole table or an error.
Expected<SignalTable> ReadHdf5Signals(const std::string& path, const std::string& source,
                                      std::vector<std::string>* warnings);

}  // namespace valvemap
