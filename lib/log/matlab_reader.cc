#include "log/matlab_reader.h"

#include <matio.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>
#include <optional>

#include "log/hdf5_reader.h"
#include "log/matlab_layout.h"
#include "log/text.h"

namespace valvemap {
namespace {

struct VariableDeleter {
  void operator()(matvar_t* variable) const { Mat_VarFree(variable); }
};
using Variable = std::unique_ptr<matvar_t, VariableDeleter>;

struct FileCloser {
  void operator()(mat_t* file) const { Mat_Close(file); }
};

// matio reports through a global log function: keep its messages off stderr (the error the
// reader returns says what went wrong). HDF5's error stack is silenced by log/hdf5_reader.cc.
void SilenceLibraries() {
  static std::once_flag once;
  std::call_once(once, [] { Mat_LogInitFunc("valvemap", [](int, char*) {}); });
}

// A corrupt element can leave matio's variable without dimensions: it has none, and no values.
bool HasDimensions(const matvar_t& variable) { return variable.dims != nullptr && variable.rank > 0; }

std::vector<std::size_t> Dimensions(const matvar_t& variable) {
  if (!HasDimensions(variable)) return {};
  return std::vector<std::size_t>(variable.dims, variable.dims + variable.rank);
}

std::size_t ElementCount(const matvar_t& variable) {
  if (!HasDimensions(variable)) return 0;
  std::size_t count = 1;
  for (int d = 0; d < variable.rank; ++d) count *= variable.dims[d];
  return count;
}

std::string Shape(const matvar_t& variable) { return ShapeText(Dimensions(variable)); }

// Fields and cells through matio, or nullptr where a corrupt file left a struct or cell
// without its data (matio does not check).
bool HasElements(const matvar_t* variable, matio_classes kind, std::size_t index) {
  if (variable == nullptr || variable->class_type != kind || variable->data == nullptr ||
      index >= ElementCount(*variable)) {
    return false;
  }
  const std::size_t per_element = kind == MAT_C_STRUCT ? Mat_VarGetNumberOfFields(const_cast<matvar_t*>(variable)) : 1;
  if (variable->nbytes < ElementCount(*variable) * per_element * sizeof(matvar_t*)) return false;
  if (kind != MAT_C_STRUCT) return true;
  char* const* names = Mat_VarGetStructFieldnames(variable);
  for (std::size_t f = 0; f < per_element; ++f) {
    if (names == nullptr || names[f] == nullptr) return false;
  }
  return true;
}
matvar_t* FieldByName(matvar_t* group, const char* name, std::size_t index) {
  return HasElements(group, MAT_C_STRUCT, index) ? Mat_VarGetStructFieldByName(group, name, index) : nullptr;
}
matvar_t* FieldByIndex(matvar_t* group, std::size_t field, std::size_t index) {
  return HasElements(group, MAT_C_STRUCT, index) ? Mat_VarGetStructFieldByIndex(group, field, index) : nullptr;
}
matvar_t* Cell(matvar_t* cells, std::size_t index) {
  return HasElements(cells, MAT_C_CELL, index) ? Mat_VarGetCell(cells, static_cast<int>(index)) : nullptr;
}

bool IsNumeric(const matvar_t& variable) {
  return variable.class_type >= MAT_C_DOUBLE && variable.class_type <= MAT_C_UINT64;
}

// What `variable` is, for messages: "a 3x2 complex matrix", "a 1x1 struct", "a 1x4 char array".
std::string Describe(const matvar_t& variable) {
  if (IsNumeric(variable)) return DescribeNumeric(Dimensions(variable), variable.isComplex != 0);
  switch (variable.class_type) {
    case MAT_C_CHAR:
      return "a " + Shape(variable) + " char array";
    case MAT_C_CELL:
      return "a " + Shape(variable) + " cell array";
    case MAT_C_STRUCT:
      return "a " + Shape(variable) + " struct" +
             (Mat_VarGetNumberOfFields(const_cast<matvar_t*>(&variable)) == 0 ? " with no fields" : "");
    case MAT_C_SPARSE:
      return "a " + Shape(variable) + " sparse matrix";
    default:
      return "a " + Shape(variable) + " object";
  }
}

// The values of a real numeric variable as doubles (column-major, as MATLAB stores them).
std::optional<std::vector<double>> RealValues(const matvar_t& variable) {
  if (!IsNumeric(variable) || variable.isComplex != 0) return std::nullopt;
  const std::size_t count = ElementCount(variable);
  if (count == 0) return std::vector<double>();
  // Checked before allocating: a corrupt file's dimensions may promise more than its data holds.
  if (variable.data == nullptr || variable.nbytes / count < Mat_SizeOf(variable.data_type)) {
    return std::nullopt;
  }
  std::vector<double> values(count);
  const auto convert = [&]<typename T>(T) {
    const T* data = static_cast<const T*>(variable.data);
    for (std::size_t i = 0; i < count; ++i) values[i] = static_cast<double>(data[i]);
  };
  switch (variable.data_type) {
    case MAT_T_DOUBLE:
      convert(double{});
      break;
    case MAT_T_SINGLE:
      convert(float{});
      break;
    case MAT_T_INT8:
      convert(std::int8_t{});
      break;
    case MAT_T_UINT8:
      convert(std::uint8_t{});
      break;
    case MAT_T_INT16:
      convert(std::int16_t{});
      break;
    case MAT_T_UINT16:
      convert(std::uint16_t{});
      break;
    case MAT_T_INT32:
      convert(std::int32_t{});
      break;
    case MAT_T_UINT32:
      convert(std::uint32_t{});
      break;
    case MAT_T_INT64:
      convert(std::int64_t{});
      break;
    case MAT_T_UINT64:
      convert(std::uint64_t{});
      break;
    default:
      return std::nullopt;
  }
  return values;
}

// The rows of a char variable, trailing padding removed; 16-bit characters (v7.3) as UTF-8.
std::optional<std::vector<std::string>> CharRows(const matvar_t* variable) {
  if (variable == nullptr || variable->class_type != MAT_C_CHAR || variable->rank != 2 || !HasDimensions(*variable)) {
    return std::nullopt;
  }
  const std::size_t rows = variable->dims[0], columns = variable->dims[1];
  const std::size_t width = Mat_SizeOf(variable->data_type);
  if (rows * columns > 0 &&
      (variable->data == nullptr || width == 0 || width > 2 || variable->nbytes < rows * columns * width)) {
    return std::nullopt;  // a corrupt file's dimensions promise more than its data holds
  }
  std::vector<std::string> text(rows);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns; ++c) {
      const std::size_t i = r + c * rows;
      const unsigned code = width == 1 ? static_cast<const unsigned char*>(variable->data)[i]
                                       : static_cast<const std::uint16_t*>(variable->data)[i];
      if (code < 0x80) {
        text[r] += static_cast<char>(code);
      } else if (code < 0x800) {
        text[r] += static_cast<char>(0xC0 | (code >> 6));
        text[r] += static_cast<char>(0x80 | (code & 0x3F));
      } else {
        text[r] += static_cast<char>(0xE0 | (code >> 12));
        text[r] += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
        text[r] += static_cast<char>(0x80 | (code & 0x3F));
      }
    }
    while (!text[r].empty() && (text[r].back() == ' ' || text[r].back() == '\0')) text[r].pop_back();
  }
  return text;
}

std::optional<std::string> CharText(const matvar_t* variable) {
  std::optional<std::vector<std::string>> rows = CharRows(variable);
  if (!rows || rows->size() > 1) return std::nullopt;
  return rows->empty() ? std::string() : rows->front();
}

// The strings of a cell array of char rows, or the rows of a char matrix.
std::optional<std::vector<std::string>> NameList(matvar_t* variable) {
  if (variable->class_type == MAT_C_CHAR) return CharRows(variable);
  if (variable->class_type != MAT_C_CELL) return std::nullopt;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < ElementCount(*variable); ++i) {
    std::optional<std::string> name = CharText(Cell(variable, i));
    if (!name) return std::nullopt;
    names.push_back(std::move(*name));
  }
  return names;
}

// The signal of one numeric variable (or field) named `header`, found at `where`.
SignalCandidate Candidate(const matvar_t* variable, std::string header, std::string where, std::string unit = "") {
  SignalCandidate candidate;
  candidate.signal.header = std::move(header);
  candidate.signal.variable = std::move(where);
  candidate.signal.unit = std::move(unit);
  if (variable == nullptr) {
    candidate.got = "nothing";
    return candidate;
  }
  const std::vector<std::size_t> dims = Dimensions(*variable);
  std::size_t long_dimensions = 0;
  for (const std::size_t d : dims) long_dimensions += d != 1 ? 1 : 0;
  std::optional<std::vector<double>> values = RealValues(*variable);
  if (values && long_dimensions <= 1 && !values->empty()) {
    candidate.signal.values = std::move(*values);
  } else {
    candidate.got = Describe(*variable);
  }
  return candidate;
}

// What the file holds, gathered variable by variable.
struct Gathered {
  std::vector<SignalCandidate> candidates;
  std::vector<NamedText> texts;
  std::vector<std::string> found;
  std::optional<std::vector<double>> simulink_time;  // the first Structure with time's
  std::string simulink_time_variable;
};

std::string FieldName(const matvar_t& variable, std::size_t f) {
  char* const* names = Mat_VarGetStructFieldnames(&variable);
  return names != nullptr && names[f] != nullptr ? names[f] : "";
}

// Simulink's "Structure with time": time, signals(i).values / .label / .units.
Expected<void> GatherSimulink(const std::string& source, matvar_t* log, Gathered* out) {
  const std::string name = log->name != nullptr ? log->name : "";
  matvar_t* time = FieldByName(log, "time", 0);
  if (time != nullptr && ElementCount(*time) > 0) {
    SignalCandidate candidate = Candidate(time, "time", name + ".time", "s");
    if (!out->simulink_time) {
      out->simulink_time = candidate.signal.values;
      out->simulink_time_variable = name + ".time";
      out->candidates.push_back(std::move(candidate));
    } else if (candidate.got.empty() && candidate.signal.values != *out->simulink_time) {
      return BadInput(source + ": variable '" + name + ".time': a second time base, not the samples of '" +
                      out->simulink_time_variable + "'");
    }
  }
  matvar_t* signals = FieldByName(log, "signals", 0);
  if (signals == nullptr || signals->class_type != MAT_C_STRUCT || ElementCount(*signals) == 0) {
    return BadInput(source + ": variable '" + name + ".signals': expected a struct array of signals, got " +
                    (signals == nullptr ? std::string("nothing") : Describe(*signals)));
  }
  const std::size_t count = ElementCount(*signals);
  for (std::size_t i = 0; i < count; ++i) {
    const std::string where = name + ".signals(" + std::to_string(i + 1) + ")";
    matvar_t* values = FieldByName(signals, "values", i);
    std::string label = CharText(FieldByName(signals, "label", i)).value_or("");
    if (label.empty()) label = "signal " + std::to_string(i + 1);
    const std::string unit = CharText(FieldByName(signals, "units", i)).value_or("");
    // An n x m values matrix is m signals, one per column.
    if (values != nullptr && values->rank == 2 && HasDimensions(*values) && values->dims[0] > 1 &&
        values->dims[1] > 1) {
      std::optional<std::vector<double>> all = RealValues(*values);
      if (all) {
        const std::size_t rows = values->dims[0];
        for (std::size_t c = 0; c < values->dims[1]; ++c) {
          SignalCandidate candidate;
          // "p [bar]" -> "p(1) [bar]": the index on the name, so the unit stays last.
          const NameAndUnit split = SplitNameAndUnit(label);
          std::string header = std::string(split.name) + "(" + std::to_string(c + 1) + ")";
          if (!split.unit.empty()) header += " [" + std::string(split.unit) + "]";
          candidate.signal = {header, unit, where + ".values",
                              std::vector<double>(all->begin() + static_cast<std::ptrdiff_t>(c * rows),
                                                  all->begin() + static_cast<std::ptrdiff_t>((c + 1) * rows))};
          out->candidates.push_back(std::move(candidate));
        }
        continue;
      }
    }
    out->candidates.push_back(Candidate(values, label, where + ".values", unit));
  }
  return {};
}

// A struct of equal-length vectors, its "units" field giving units by name or in order.
Expected<void> GatherStruct(const std::string& source, matvar_t* group, Gathered* out) {
  const std::string name = group->name != nullptr ? group->name : "";
  const unsigned fields = Mat_VarGetNumberOfFields(group);
  if (fields == 0 || ElementCount(*group) != 1) {
    return BadInput(source + ": variable '" + name + "': expected a struct of equal-length vectors, got " +
                    Describe(*group));
  }
  matvar_t* units = FieldByName(group, "units", 0);
  const std::optional<std::vector<std::string>> unit_list = units != nullptr ? NameList(units) : std::nullopt;
  std::size_t numeric_index = 0;
  for (unsigned f = 0; f < fields; ++f) {
    const std::string field = FieldName(*group, f);
    matvar_t* value = FieldByIndex(group, f, 0);
    if (value == nullptr || value == units) continue;
    if (value->class_type == MAT_C_CHAR) {
      if (std::optional<std::string> text = CharText(value)) out->texts.push_back({field, *text});
      continue;
    }
    std::string unit;
    if (units != nullptr && units->class_type == MAT_C_STRUCT) {
      unit = CharText(FieldByName(units, field.c_str(), 0)).value_or("");
    } else if (unit_list && numeric_index < unit_list->size()) {
      unit = (*unit_list)[numeric_index];
    }
    ++numeric_index;
    out->candidates.push_back(Candidate(value, field, name + "." + field, unit));
  }
  return {};
}

// A numeric matrix whose columns `names` name; `units` in the same order when given.
void GatherTable(const matvar_t& table, const std::vector<std::string>& names, const std::vector<std::string>* units,
                 Gathered* out) {
  const std::string name = table.name != nullptr ? table.name : "";
  std::optional<std::vector<double>> values = RealValues(table);
  const std::size_t rows = table.dims[0];
  for (std::size_t c = 0; c < names.size(); ++c) {
    SignalCandidate candidate;
    candidate.signal.header = names[c];
    candidate.signal.unit = units != nullptr ? (*units)[c] : "";
    candidate.signal.variable = name + "(:," + std::to_string(c + 1) + ")";
    if (!values) {
      candidate.got = Describe(table);
    } else {
      candidate.signal.values.assign(values->begin() + static_cast<std::ptrdiff_t>(c * rows),
                                     values->begin() + static_cast<std::ptrdiff_t>((c + 1) * rows));
    }
    out->candidates.push_back(std::move(candidate));
  }
}

bool IsNamed(const matvar_t& variable, std::string_view name) {
  return variable.name != nullptr && name == variable.name;
}

Expected<SignalTable> TableOfVariables(const std::string& source, std::vector<Variable>& variables,
                                       std::vector<std::string>* warnings) {
  Gathered gathered;
  // Name lists (cell arrays, char matrices) first: a matrix takes the one of its width.
  std::vector<std::pair<matvar_t*, std::vector<std::string>>> lists;
  std::vector<bool> used(variables.size(), false);
  for (std::size_t v = 0; v < variables.size(); ++v) {
    matvar_t& variable = *variables[v];
    std::string found = variable.name != nullptr ? variable.name : "";
    gathered.found.push_back(found.insert(0, 1, '\'').append("' (").append(Describe(variable)).append(")"));
    if (variable.class_type == MAT_C_CELL ||
        (variable.class_type == MAT_C_CHAR && variable.rank == 2 && variable.dims[0] > 1)) {
      if (std::optional<std::vector<std::string>> names = NameList(&variable)) {
        lists.emplace_back(&variable, std::move(*names));
      }
    }
  }
  const auto take_list = [&](std::size_t width, bool units) -> const std::vector<std::string>* {
    for (auto& [variable, names] : lists) {
      if (names.size() != width || IsNamed(*variable, "units") != units) continue;
      for (std::size_t v = 0; v < variables.size(); ++v) {
        if (variables[v].get() == variable) used[v] = true;
      }
      return &names;
    }
    return nullptr;
  };
  matvar_t* unit_struct = nullptr;
  for (std::size_t v = 0; v < variables.size(); ++v) {
    matvar_t& variable = *variables[v];
    const std::string name = variable.name != nullptr ? variable.name : "";
    if (variable.class_type == MAT_C_STRUCT && IsNamed(variable, "units")) {
      used[v] = true;  // units of the vectors beside it, by name: applied below
      unit_struct = &variable;
    } else if (variable.class_type == MAT_C_STRUCT) {
      used[v] = true;
      const bool simulink = ElementCount(variable) == 1 && FieldByName(&variable, "signals", 0) != nullptr;
      Expected<void> gathered_struct =
          simulink ? GatherSimulink(source, &variable, &gathered) : GatherStruct(source, &variable, &gathered);
      if (!gathered_struct) return std::unexpected(gathered_struct.error());
    } else if (IsNumeric(variable) || variable.class_type == MAT_C_SPARSE) {
      used[v] = true;
      const bool matrix = variable.rank == 2 && variable.dims[0] > 1 && variable.dims[1] > 1;
      const std::vector<std::string>* names = matrix ? take_list(variable.dims[1], false) : nullptr;
      if (names != nullptr) {
        GatherTable(variable, *names, take_list(variable.dims[1], true), &gathered);
      } else {
        gathered.candidates.push_back(Candidate(&variable, name, name));
      }
    } else if (variable.class_type == MAT_C_CHAR && variable.dims[0] <= 1) {
      used[v] = true;
      gathered.texts.push_back({name, CharText(&variable).value_or("")});
    }
  }
  if (unit_struct != nullptr) {
    for (SignalCandidate& candidate : gathered.candidates) {
      if (candidate.signal.unit.empty() && candidate.signal.variable == candidate.signal.header) {
        candidate.signal.unit = CharText(FieldByName(unit_struct, candidate.signal.header.c_str(), 0)).value_or("");
      }
    }
  }
  for (std::size_t v = 0; v < variables.size(); ++v) {
    if (!used[v]) {
      warnings->push_back(source + ": variable '" +
                          std::string(variables[v]->name != nullptr ? variables[v]->name : "") + "' (" +
                          Describe(*variables[v]) + ") not used");
    }
  }
  return TableFromCandidates(source, std::move(gathered.candidates), std::move(gathered.texts), gathered.found);
}

Expected<std::string> FileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return BadInput("cannot open " + path + ": " + std::strerror(errno));
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

Expected<SignalTable> ReadMatlabSignals(const std::string& path, const std::string& source, RecordingFormat format,
                                        std::vector<std::string>* warnings) {
  SilenceLibraries();
  std::optional<std::vector<std::size_t>> offsets;
  if (format == RecordingFormat::kMat73) {
    // matio opens a broken v7.3 file and then finds no variables in it: ask HDF5 why first.
    if (std::optional<std::string> failure = Hdf5OpenFailure(path)) {
      return BadInput(source + ": cannot be read as MAT v7.3: " + *failure);
    }
  } else {
    Expected<std::string> bytes = FileBytes(path);
    if (!bytes) return std::unexpected(bytes.error());
    Expected<std::vector<std::size_t>> walked = CheckMatLayout(source, *bytes, format);
    if (!walked) return std::unexpected(walked.error());
    offsets = std::move(*walked);
  }
  std::unique_ptr<mat_t, FileCloser> file(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
  if (file == nullptr) {
    return BadInput(source + ": cannot be read as " + std::string(ToString(format)) + " (a corrupt or truncated file)");
  }
  std::vector<Variable> variables;
  // v4 and v5: every allocation matio makes is bounded by CheckMatLayout above.
  while (Variable variable{Mat_VarReadNext(file.get())}) {
    if (!HasDimensions(*variable)) {
      const std::size_t n = variables.size();
      return BadInput(source + ": " +
                      (offsets && n < offsets->size()
                           ? "element " + std::to_string(n + 1) + " at byte " + std::to_string((*offsets)[n])
                           : "variable " + std::to_string(n + 1)) +
                      ": no dimensions (a corrupt element)");
    }
    variables.push_back(std::move(variable));
  }
  if (!offsets && variables.size() < Hdf5RootObjectCount(path)) {
    return BadInput(source + ": variable " + std::to_string(variables.size() + 1) +
                    " cannot be read (a corrupt or unsupported dataset)");
  }
  if (offsets && variables.size() < offsets->size()) {
    return BadInput(source + ": element " + std::to_string(variables.size() + 1) + " at byte " +
                    std::to_string((*offsets)[variables.size()]) +
                    " cannot be read (a corrupt or unsupported element)");
  }
  return TableOfVariables(source, variables, warnings);
}

}  // namespace valvemap
