// Test helper: one table of signals written as a CSV file, a MAT-file (v5 or v7.3, through
// matio's write API) or an HDF5 file (through the HDF5 C API), in each layout the readers take
// (lib/log/matlab_reader.h, lib/log/hdf5_reader.h). Link PkgConfig::MATIO and hdf5::hdf5.
#pragma once

#include <gtest/gtest.h>
#include <hdf5.h>
#include <matio.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace valvemap::testing {

struct TableColumn {
  std::string name;  // a MATLAB identifier: "x", "dp_true"
  std::string unit;  // "mm"; empty for none
  std::vector<double> values;
};

struct TestTable {
  std::vector<TableColumn> columns;
  std::vector<std::pair<std::string, std::string>> metadata;  // key (an identifier), text
};

enum class MatLayout {
  kVectors,          // one vector per signal; units in a struct variable "units"
  kMatrixCellNames,  // "data" matrix, "names" cell array with "name [unit]"
  kMatrixCharNames,  // "data" matrix, "names" and "units" char matrices
  kStruct,           // struct "run" of vectors, its "units" field a struct of strings
  kSimulink,         // "Structure with time" "log": time, signals(i).values, .label "name [unit]"
};
enum class Hdf5Layout {
  kGroup,     // group "/run" of 1-D datasets with a "units" attribute each
  kCompound,  // one compound dataset "/table", members "name [unit]"
};

inline std::string WithUnit(const TableColumn& column) {
  return column.unit.empty() ? column.name : column.name + " [" + column.unit + "]";
}

// 17 significant digits: the text carries the very doubles the binary files hold.
inline void WriteCsv(const std::string& path, const TestTable& table) {
  std::ofstream out(path);
  for (const auto& [key, text] : table.metadata) out << "# " << key << ": " << text << "\n";
  for (std::size_t c = 0; c < table.columns.size(); ++c) out << (c ? "," : "") << WithUnit(table.columns[c]);
  out << "\n";
  char cell[40];
  for (std::size_t r = 0; r < table.columns.front().values.size(); ++r) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      std::snprintf(cell, sizeof cell, "%.17g", table.columns[c].values[r]);
      out << (c ? "," : "") << cell;
    }
    out << "\n";
  }
}

namespace detail {

inline matvar_t* MatText(const char* name, const std::string& text) {
  size_t dims[2] = {1, text.size()};
  return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims, const_cast<char*>(text.data()), 0);
}

inline matvar_t* MatVector(const char* name, const std::vector<double>& values) {
  size_t dims[2] = {values.size(), 1};
  return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(values.data()), 0);
}

// A char matrix of `rows`, space padded as MATLAB's char() pads.
inline matvar_t* MatCharMatrix(const char* name, const std::vector<std::string>& rows, std::vector<char>* storage) {
  std::size_t width = 1;
  for (const std::string& row : rows) width = std::max(width, row.size());
  storage->assign(rows.size() * width, ' ');
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows[r].size(); ++c) (*storage)[r + c * rows.size()] = rows[r][c];
  }
  size_t dims[2] = {rows.size(), width};
  return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims, storage->data(), 0);
}

inline matvar_t* MatStruct(const char* name, const std::vector<std::string>& fields, size_t count = 1) {
  std::vector<const char*> names;
  for (const std::string& field : fields) names.push_back(field.c_str());
  names.push_back(nullptr);  // matio counts the fields up to it
  size_t dims[2] = {1, count};
  return Mat_VarCreateStruct2(name, 2, dims, names.data());
}

inline void Write(mat_t* file, matvar_t* variable) {
  ASSERT_NE(variable, nullptr);
  ASSERT_EQ(Mat_VarWrite(file, variable, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(variable);
}

}  // namespace detail

inline void WriteMat(const std::string& path, const TestTable& table, MatLayout layout, mat_ft version) {
  using namespace detail;
  mat_t* file = Mat_CreateVer(path.c_str(), nullptr, version);
  ASSERT_NE(file, nullptr);
  const std::size_t rows = table.columns.front().values.size();
  std::vector<std::string> names, units, headers;
  for (const TableColumn& column : table.columns) {
    names.push_back(column.name);
    units.push_back(column.unit);
    headers.push_back(WithUnit(column));
  }
  if (layout != MatLayout::kStruct) {
    for (const auto& [key, text] : table.metadata) Write(file, MatText(key.c_str(), text));
  }
  std::vector<double> matrix;
  for (const TableColumn& column : table.columns)
    matrix.insert(matrix.end(), column.values.begin(), column.values.end());
  std::vector<char> names_storage, units_storage;
  switch (layout) {
    case MatLayout::kVectors: {
      for (const TableColumn& column : table.columns) Write(file, MatVector(column.name.c_str(), column.values));
      matvar_t* unit_struct = MatStruct("units", names);
      for (std::size_t c = 0; c < names.size(); ++c) {
        Mat_VarSetStructFieldByName(unit_struct, names[c].c_str(), 0, MatText(nullptr, units[c]));
      }
      Write(file, unit_struct);
      break;
    }
    case MatLayout::kMatrixCellNames: {
      size_t dims[2] = {rows, table.columns.size()};
      Write(file, Mat_VarCreate("data", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, matrix.data(), 0));
      size_t cell_dims[2] = {1, headers.size()};
      matvar_t* cell = Mat_VarCreate("names", MAT_C_CELL, MAT_T_CELL, 2, cell_dims, nullptr, 0);
      for (std::size_t c = 0; c < headers.size(); ++c) {
        Mat_VarSetCell(cell, static_cast<int>(c), MatText(nullptr, headers[c]));
      }
      Write(file, cell);
      break;
    }
    case MatLayout::kMatrixCharNames: {
      size_t dims[2] = {rows, table.columns.size()};
      Write(file, Mat_VarCreate("data", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, matrix.data(), 0));
      Write(file, MatCharMatrix("names", names, &names_storage));
      Write(file, MatCharMatrix("units", units, &units_storage));
      break;
    }
    case MatLayout::kStruct: {
      std::vector<std::string> fields = names;
      fields.push_back("units");
      for (const auto& [key, text] : table.metadata) fields.push_back(key);
      matvar_t* run = MatStruct("run", fields);
      matvar_t* unit_struct = MatStruct(nullptr, names);
      for (std::size_t c = 0; c < names.size(); ++c) {
        Mat_VarSetStructFieldByName(run, names[c].c_str(), 0, MatVector(nullptr, table.columns[c].values));
        Mat_VarSetStructFieldByName(unit_struct, names[c].c_str(), 0, MatText(nullptr, units[c]));
      }
      Mat_VarSetStructFieldByName(run, "units", 0, unit_struct);
      for (const auto& [key, text] : table.metadata) {
        Mat_VarSetStructFieldByName(run, key.c_str(), 0, MatText(nullptr, text));
      }
      Write(file, run);
      break;
    }
    case MatLayout::kSimulink: {
      // The first column is the time: Simulink's time field, in s.
      matvar_t* log = MatStruct("log", {"time", "signals", "blockName"});
      Mat_VarSetStructFieldByName(log, "time", 0, MatVector(nullptr, table.columns.front().values));
      matvar_t* signals = MatStruct(nullptr, {"values", "dimensions", "label"}, table.columns.size() - 1);
      for (std::size_t c = 1; c < table.columns.size(); ++c) {
        Mat_VarSetStructFieldByName(signals, "values", c - 1, MatVector(nullptr, table.columns[c].values));
        const double one = 1.0;
        size_t scalar[2] = {1, 1};
        Mat_VarSetStructFieldByName(
            signals, "dimensions", c - 1,
            Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, scalar, const_cast<double*>(&one), 0));
        Mat_VarSetStructFieldByName(signals, "label", c - 1, MatText(nullptr, headers[c]));
      }
      Mat_VarSetStructFieldByName(log, "signals", 0, signals);
      Mat_VarSetStructFieldByName(log, "blockName", 0, MatText(nullptr, "rig/To Workspace"));
      Write(file, log);
      break;
    }
  }
  Mat_Close(file);
}

namespace detail {

inline void Hdf5StringAttribute(hid_t object, const std::string& name, const std::string& text) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, std::max<std::size_t>(text.size(), 1));
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attribute = H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  std::string padded = text;
  padded.resize(std::max<std::size_t>(text.size(), 1), '\0');
  H5Awrite(attribute, type, padded.data());
  H5Aclose(attribute);
  H5Sclose(space);
  H5Tclose(type);
}

}  // namespace detail

inline void WriteHdf5(const std::string& path, const TestTable& table, Hdf5Layout layout) {
  using namespace detail;
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const auto& [key, text] : table.metadata) Hdf5StringAttribute(file, key, text);
  const hsize_t rows = table.columns.front().values.size();
  if (layout == Hdf5Layout::kGroup) {
    // Creation order tracked, so the columns come back in the order written.
    const hid_t create = H5Pcreate(H5P_GROUP_CREATE);
    H5Pset_link_creation_order(create, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    const hid_t group = H5Gcreate2(file, "run", H5P_DEFAULT, create, H5P_DEFAULT);
    for (const TableColumn& column : table.columns) {
      const hid_t space = H5Screate_simple(1, &rows, nullptr);
      const hid_t dataset =
          H5Dcreate2(group, column.name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, column.values.data());
      if (!column.unit.empty()) Hdf5StringAttribute(dataset, "units", column.unit);
      H5Dclose(dataset);
      H5Sclose(space);
    }
    H5Gclose(group);
    H5Pclose(create);
  } else {
    const std::size_t width = table.columns.size();
    const hid_t type = H5Tcreate(H5T_COMPOUND, width * sizeof(double));
    for (std::size_t c = 0; c < width; ++c) {
      H5Tinsert(type, WithUnit(table.columns[c]).c_str(), c * sizeof(double), H5T_NATIVE_DOUBLE);
    }
    std::vector<double> records(rows * width);
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < width; ++c) records[r * width + c] = table.columns[c].values[r];
    }
    const hid_t space = H5Screate_simple(1, &rows, nullptr);
    const hid_t dataset = H5Dcreate2(file, "table", type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, records.data());
    H5Dclose(dataset);
    H5Sclose(space);
    H5Tclose(type);
  }
  H5Fclose(file);
}

}  // namespace valvemap::testing
