#include "log/hdf5_reader.h"

#include <hdf5.h>

#include <mutex>
#include <optional>

namespace valvemap {
namespace {

// An HDF5 identifier closed by the function that matches its kind.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// The innermost message on HDF5's error stack ("truncated file: eof = ..."), then cleared.
std::string LastError() {
  std::string message;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* error, void* data) -> herr_t {
        if (n == 0 && error->desc != nullptr) *static_cast<std::string*>(data) = error->desc;
        return 0;
      },
      &message);
  H5Eclear2(H5E_DEFAULT);
  return message.empty() ? "unreadable" : message;
}

// The strings of an attribute or dataset of string type (fixed or variable length).
std::optional<std::vector<std::string>> Strings(hid_t object, bool attribute) {
  Handle type(attribute ? H5Aget_type(object) : H5Dget_type(object), H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING) return std::nullopt;
  Handle space(attribute ? H5Aget_space(object) : H5Dget_space(object), H5Sclose);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count < 0) return std::nullopt;
  std::vector<std::string> strings(static_cast<std::size_t>(count));
  const auto read = [&](hid_t memory, void* buffer) {
    return attribute ? H5Aread(object, memory, buffer) : H5Dread(object, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
  };
  if (H5Tis_variable_str(type.get()) > 0) {
    Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memory.get(), H5T_VARIABLE);
    std::vector<char*> buffer(strings.size(), nullptr);
    if (read(memory.get(), buffer.data()) < 0) return std::nullopt;
    for (std::size_t i = 0; i < strings.size(); ++i) strings[i] = buffer[i] != nullptr ? buffer[i] : "";
    H5Dvlen_reclaim(memory.get(), space.get(), H5P_DEFAULT, buffer.data());
  } else {
    const std::size_t width = H5Tget_size(type.get());
    std::vector<char> buffer(width * strings.size() + 1, '\0');
    if (read(type.get(), buffer.data()) < 0) return std::nullopt;
    for (std::size_t i = 0; i < strings.size(); ++i) {
      std::string text(buffer.data() + i * width, width);
      text.resize(text.find('\0') == std::string::npos ? width : text.find('\0'));
      while (!text.empty() && text.back() == ' ') text.pop_back();
      strings[i] = text;
    }
  }
  return strings;
}

std::optional<std::string> StringAttribute(hid_t object, const char* name) {
  if (H5Aexists(object, name) <= 0) return std::nullopt;
  Handle attribute(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
  std::optional<std::vector<std::string>> strings = Strings(attribute.get(), true);
  if (!strings || strings->size() != 1) return std::nullopt;
  return strings->front();
}

// String attributes of `object` other than units, as metadata.
void GatherTextAttributes(hid_t object, std::vector<NamedText>* texts) {
  H5O_info_t info;
  if (H5Oget_info2(object, &info, H5O_INFO_NUM_ATTRS) < 0) return;
  for (hsize_t a = 0; a < info.num_attrs; ++a) {
    Handle attribute(H5Aopen_by_idx(object, ".", H5_INDEX_NAME, H5_ITER_INC, a, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!attribute.valid()) continue;
    char name[256] = {};
    H5Aget_name(attribute.get(), sizeof name, name);
    if (std::string_view(name) == "units" || std::string_view(name) == "unit") continue;
    std::optional<std::vector<std::string>> strings = Strings(attribute.get(), true);
    if (strings && strings->size() == 1) texts->push_back({name, strings->front()});
  }
}

std::vector<std::size_t> Dimensions(hid_t space) {
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return std::vector<std::size_t>(dims.begin(), dims.end());
}

// The link names of `group` in creation order when it is tracked, else by name.
std::vector<std::string> Links(hid_t group) {
  std::vector<std::string> names;
  const auto add = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  };
  if (H5Literate(group, H5_INDEX_CRT_ORDER, H5_ITER_INC, nullptr, add, &names) < 0) {
    H5Eclear2(H5E_DEFAULT);
    names.clear();
    H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, add, &names);
  }
  return names;
}

H5O_type_t ObjectType(hid_t group, const std::string& name) {
  H5O_info_t info;
  if (H5Oget_info_by_name2(group, name.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0) return H5O_TYPE_UNKNOWN;
  return info.type;
}

// The members of a compound dataset, one signal each.
Expected<void> GatherCompound(const std::string& source, hid_t dataset, const std::string& where, hid_t type,
                              std::vector<SignalCandidate>* candidates) {
  Handle space(H5Dget_space(dataset), H5Sclose);
  const std::vector<std::size_t> dims = Dimensions(space.get());
  const std::size_t rows = dims.size() == 1 ? dims[0] : 0;
  std::vector<std::string> units;
  if (H5Aexists(dataset, "units") > 0) {
    Handle attribute(H5Aopen(dataset, "units", H5P_DEFAULT), H5Aclose);
    units = Strings(attribute.get(), true).value_or(std::vector<std::string>{});
  }
  const int members = H5Tget_nmembers(type);
  for (int m = 0; m < members; ++m) {
    char* raw = H5Tget_member_name(type, static_cast<unsigned>(m));
    const std::string member = raw != nullptr ? raw : "";
    H5free_memory(raw);
    SignalCandidate candidate;
    candidate.signal.header = member;
    candidate.signal.variable = where + "." + member;
    if (static_cast<std::size_t>(m) < units.size()) candidate.signal.unit = units[static_cast<std::size_t>(m)];
    const H5T_class_t member_class = H5Tget_member_class(type, static_cast<unsigned>(m));
    if (dims.size() != 1 || (member_class != H5T_INTEGER && member_class != H5T_FLOAT)) {
      candidate.got =
          dims.size() != 1 ? "a compound dataset of rank " + std::to_string(dims.size()) : "a non-numeric member";
      candidates->push_back(std::move(candidate));
      continue;
    }
    // A memory type holding only this member, as double: HDF5 picks it out and converts it.
    Handle memory(H5Tcreate(H5T_COMPOUND, sizeof(double)), H5Tclose);
    H5Tinsert(memory.get(), member.c_str(), 0, H5T_NATIVE_DOUBLE);
    candidate.signal.values.resize(rows);
    if (rows > 0 && H5Dread(dataset, memory.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, candidate.signal.values.data()) < 0) {
      return BadInput(source + ": variable '" + candidate.signal.variable + "': cannot be read: " + LastError());
    }
    candidates->push_back(std::move(candidate));
  }
  return {};
}

Expected<SignalTable> TableOfGroup(const std::string& source, hid_t root) {
  std::vector<NamedText> texts;
  GatherTextAttributes(root, &texts);
  // Descend while a group holds one subgroup and no dataset.
  std::string path = "/";
  std::vector<std::string> links = Links(root);
  while (links.size() == 1 && ObjectType(root, path + links.front()) == H5O_TYPE_GROUP) {
    path += links.front() + "/";
    Handle group(H5Gopen2(root, path.c_str(), H5P_DEFAULT), H5Gclose);
    GatherTextAttributes(group.get(), &texts);
    links = Links(group.get());
  }
  std::vector<SignalCandidate> candidates;
  std::vector<std::string> found;
  for (const std::string& link : links) {
    const std::string where = path + link;
    if (ObjectType(root, where) != H5O_TYPE_DATASET) {
      found.push_back("'" + where + "' (a group)");
      continue;
    }
    Handle dataset(H5Dopen2(root, where.c_str(), H5P_DEFAULT), H5Dclose);
    if (!dataset.valid()) return BadInput(source + ": variable '" + where + "': cannot be read: " + LastError());
    Handle type(H5Dget_type(dataset.get()), H5Tclose);
    Handle space(H5Dget_space(dataset.get()), H5Sclose);
    const std::vector<std::size_t> dims = Dimensions(space.get());
    const H5T_class_t type_class = H5Tget_class(type.get());
    if (type_class == H5T_STRING) {
      std::optional<std::vector<std::string>> strings = Strings(dataset.get(), false);
      if (strings && strings->size() == 1) texts.push_back({link, strings->front()});
      found.push_back("'" + where + "' (a string dataset)");
      continue;
    }
    if (type_class == H5T_COMPOUND) {
      found.push_back("'" + where + "' (a compound dataset)");
      if (Expected<void> table = GatherCompound(source, dataset.get(), where, type.get(), &candidates); !table) {
        return std::unexpected(table.error());
      }
      continue;
    }
    SignalCandidate candidate;
    candidate.signal.header = link;
    candidate.signal.variable = where;
    candidate.signal.unit =
        StringAttribute(dataset.get(), "units").value_or(StringAttribute(dataset.get(), "unit").value_or(""));
    std::size_t count = 1, long_dimensions = 0;
    for (const std::size_t d : dims) {
      count *= d;
      long_dimensions += d != 1 ? 1 : 0;
    }
    const std::string shape = ShapeText(dims);
    found.push_back("'" + where + "' (a " + shape + " dataset)");
    if ((type_class != H5T_INTEGER && type_class != H5T_FLOAT) || long_dimensions > 1 || count == 0) {
      candidate.got = "a " + (shape.empty() ? std::string("scalar") : shape) +
                      (type_class == H5T_INTEGER || type_class == H5T_FLOAT ? "" : " non-numeric") + " dataset";
    } else {
      candidate.signal.values.resize(count);
      if (H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, candidate.signal.values.data()) <
          0) {
        return BadInput(source + ": variable '" + where + "': cannot be read: " + LastError());
      }
    }
    candidates.push_back(std::move(candidate));
  }
  return TableFromCandidates(source, std::move(candidates), std::move(texts), found);
}

void SilenceErrorStack() {
  static std::once_flag once;
  std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

}  // namespace

std::optional<std::string> Hdf5OpenFailure(const std::string& path) {
  SilenceErrorStack();
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) return LastError();
  return std::nullopt;
}

std::size_t Hdf5RootObjectCount(const std::string& path) {
  SilenceErrorStack();
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) return 0;
  std::size_t count = 0;
  for (const std::string& link : Links(file.get())) count += link.starts_with('#') ? 0 : 1;
  return count;
}

Expected<SignalTable> ReadHdf5Signals(const std::string& path, const std::string& source, std::vector<std::string>*) {
  if (std::optional<std::string> failure = Hdf5OpenFailure(path)) {
    return BadInput(source + ": cannot be read as HDF5: " + *failure);
  }
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  Handle root(H5Gopen2(file.get(), "/", H5P_DEFAULT), H5Gclose);
  if (!root.valid()) return BadInput(source + ": cannot be read as HDF5: " + LastError());
  return TableOfGroup(source, root.get());
}

}  // namespace valvemap
