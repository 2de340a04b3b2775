// RAII over the HDF5 C library, errors as messages that name the file and the object.
#include "app/case/hdf5_file.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>

namespace flumelab {

namespace {

// The library prints its error stack to stderr unless told not to (per thread).
void silence_library() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

herr_t keep_innermost(unsigned, const H5E_error2_t* error, void* data) {
  auto* text = static_cast<std::string*>(data);
  if (error && error->desc && *error->desc) *text = error->desc;
  return 0;
}

hid_t memory_type(Hdf5Element element) {
  switch (element) {
    case Hdf5Element::float64: return H5T_NATIVE_DOUBLE;
    case Hdf5Element::float32: return H5T_NATIVE_FLOAT;
    case Hdf5Element::int16: return H5T_NATIVE_INT16;
    case Hdf5Element::int32: return H5T_NATIVE_INT32;
    case Hdf5Element::int64: return H5T_NATIVE_INT64;
    case Hdf5Element::uint8: return H5T_NATIVE_UINT8;
  }
  return H5T_NATIVE_DOUBLE;
}

hid_t file_type(Hdf5Element element) {
  switch (element) {
    case Hdf5Element::float64: return H5T_IEEE_F64LE;
    case Hdf5Element::float32: return H5T_IEEE_F32LE;
    case Hdf5Element::int16: return H5T_STD_I16LE;
    case Hdf5Element::int32: return H5T_STD_I32LE;
    case Hdf5Element::int64: return H5T_STD_I64LE;
    case Hdf5Element::uint8: return H5T_STD_U8LE;
  }
  return H5T_IEEE_F64LE;
}

Hdf5Handle utf8_string_type() {
  Hdf5Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.id(), H5T_VARIABLE);
  H5Tset_cset(type.id(), H5T_CSET_UTF8);
  return type;
}

}  // namespace

void throw_hdf5_error(const std::string& path, const std::string& object, const std::string& what) {
  std::string innermost;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, keep_innermost, &innermost);
  H5Eclear2(H5E_DEFAULT);
  // A failed system call comes as "file write failed: time = ..., errno = 28, error message = 'No
  // space left on device', buf = ...": keep the system's message.
  const std::string marker = "error message = '";
  if (const std::size_t at = innermost.find(marker); at != std::string::npos) {
    const std::size_t begin = at + marker.size(), end = innermost.find('\'', begin);
    innermost = innermost.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  }
  std::replace(innermost.begin(), innermost.end(), '\n', ' ');
  std::string message = path;
  if (!object.empty()) message += ": " + object;
  message += ": " + what;
  if (!innermost.empty()) message += " (HDF5: " + innermost + ")";
  throw Hdf5Error(message);
}

void keep_hdf5_exit_handler_off() { H5dont_atexit(); }

Hdf5Handle& Hdf5Handle::operator=(Hdf5Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = other.id_;
    other.id_ = -1;
  }
  return *this;
}

void Hdf5Handle::reset() {
  if (id_ < 0) return;
  switch (H5Iget_type(id_)) {
    case H5I_FILE: H5Fclose(id_); break;
    case H5I_GROUP: H5Gclose(id_); break;
    case H5I_DATASET: H5Dclose(id_); break;
    case H5I_DATASPACE: H5Sclose(id_); break;
    case H5I_DATATYPE: H5Tclose(id_); break;
    case H5I_ATTR: H5Aclose(id_); break;
    case H5I_GENPROP_LST: H5Pclose(id_); break;
    default: break;
  }
  id_ = -1;
}

std::uint64_t Hdf5DatasetInfo::elements() const {
  return std::accumulate(dimensions.begin(), dimensions.end(), std::uint64_t{1}, std::multiplies<>());
}

Hdf5File Hdf5File::create(const std::string& path) {
  silence_library();
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) throw_hdf5_error(path, "", "cannot create the HDF5 file");
  return Hdf5File(path, Hdf5Handle(file));
}

Hdf5File Hdf5File::open(const std::string& path, bool writable) {
  silence_library();
  const hid_t file = H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw_hdf5_error(path, "", "cannot open the HDF5 file");
  return Hdf5File(path, Hdf5Handle(file));
}

void Hdf5File::fail(const std::string& object, const std::string& what) const { throw_hdf5_error(path_, object, what); }

void Hdf5File::make_group(const std::string& group) {
  silence_library();
  std::string prefix;
  std::size_t start = 1;
  while (start <= group.size()) {
    const std::size_t end = std::min(group.find('/', start), group.size());
    prefix = group.substr(0, end);
    if (!prefix.empty() && prefix != "/" && !exists(prefix)) {
      Hdf5Handle created(H5Gcreate2(file_.id(), prefix.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
      if (!created.valid()) fail(prefix, "cannot create the group");
    }
    start = end + 1;
  }
}

bool Hdf5File::exists(const std::string& object) const {
  silence_library();
  if (object == "/" || object.empty()) return true;
  // Each parent must exist before H5Lexists may be asked about the child.
  std::size_t start = 1;
  while (start <= object.size()) {
    const std::size_t end = std::min(object.find('/', start), object.size());
    const std::string prefix = object.substr(0, end);
    if (H5Lexists(file_.id(), prefix.c_str(), H5P_DEFAULT) <= 0) {
      H5Eclear2(H5E_DEFAULT);
      return false;
    }
    if (end < object.size() && H5Oexists_by_name(file_.id(), prefix.c_str(), H5P_DEFAULT) <= 0) {
      H5Eclear2(H5E_DEFAULT);
      return false;
    }
    start = end + 1;
  }
  // The link exists; a dangling external link (its file missing) is no object.
  const htri_t resolves = H5Oexists_by_name(file_.id(), object.c_str(), H5P_DEFAULT);
  H5Eclear2(H5E_DEFAULT);
  return resolves > 0;
}

std::vector<std::string> Hdf5File::members(const std::string& group) const {
  silence_library();
  Hdf5Handle g(H5Gopen2(file_.id(), group.c_str(), H5P_DEFAULT));
  if (!g.valid()) fail(group, "no such group");
  H5G_info_t info;
  if (H5Gget_info(g.id(), &info) < 0) fail(group, "cannot list the group");
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t length = H5Lget_name_by_idx(g.id(), ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    if (length < 0) fail(group, "cannot read a member's name");
    std::string name(static_cast<std::size_t>(length), '\0');
    H5Lget_name_by_idx(g.id(), ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size() + 1, H5P_DEFAULT);
    names.push_back(name);
  }
  return names;
}

void Hdf5File::write(const std::string& dataset, Hdf5Element element, const std::vector<std::uint64_t>& dimensions,
                     const void* data, bool compress, bool extendible) {
  silence_library();
  const std::size_t slash = dataset.rfind('/');
  if (slash != std::string::npos && slash > 0) make_group(dataset.substr(0, slash));
  std::vector<hsize_t> dims(dimensions.begin(), dimensions.end());
  std::vector<hsize_t> max_dims = dims;
  if (extendible && !max_dims.empty()) max_dims[0] = H5S_UNLIMITED;
  Hdf5Handle space(dims.empty() ? H5Screate(H5S_SCALAR)
                                : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max_dims.data()));
  if (!space.valid()) fail(dataset, "cannot describe the dataset's shape");
  Hdf5Handle properties(H5Pcreate(H5P_DATASET_CREATE));
  const std::uint64_t elements = std::accumulate(dimensions.begin(), dimensions.end(), std::uint64_t{1}, std::multiplies<>());
  if ((compress || extendible) && !dims.empty()) {
    // Chunks of about 64 k elements along the first dimension, whole in the others.
    std::vector<hsize_t> chunk = dims;
    const hsize_t row = dims.size() > 1 ? std::accumulate(dims.begin() + 1, dims.end(), hsize_t{1}, std::multiplies<>()) : 1;
    chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(std::max<hsize_t>(dims[0], 1), 65536 / std::max<hsize_t>(row, 1)));
    if (extendible) chunk[0] = std::max<hsize_t>(chunk[0], 64);
    H5Pset_chunk(properties.id(), static_cast<int>(chunk.size()), chunk.data());
    if (compress && elements > 0) {
      H5Pset_shuffle(properties.id());
      H5Pset_deflate(properties.id(), 1);
    }
  }
  Hdf5Handle set(H5Dcreate2(file_.id(), dataset.c_str(), file_type(element), space.id(), H5P_DEFAULT, properties.id(),
                            H5P_DEFAULT));
  if (!set.valid()) fail(dataset, "cannot create the dataset");
  if (elements > 0 && H5Dwrite(set.id(), memory_type(element), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(dataset, "cannot write the dataset");
}

void Hdf5File::write_doubles(const std::string& dataset, const std::vector<double>& values,
                             const std::vector<std::uint64_t>& dimensions, bool extendible) {
  write(dataset, Hdf5Element::float64, dimensions.empty() ? std::vector<std::uint64_t>{values.size()} : dimensions,
        values.data(), false, extendible);
}

void Hdf5File::write_string(const std::string& dataset, const std::string& text) {
  silence_library();
  const std::size_t slash = dataset.rfind('/');
  if (slash != std::string::npos && slash > 0) make_group(dataset.substr(0, slash));
  Hdf5Handle type = utf8_string_type();
  Hdf5Handle space(H5Screate(H5S_SCALAR));
  Hdf5Handle set(H5Dcreate2(file_.id(), dataset.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!set.valid()) fail(dataset, "cannot create the text dataset");
  const char* pointer = text.c_str();
  if (H5Dwrite(set.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &pointer) < 0) fail(dataset, "cannot write the text");
}

Hdf5DatasetInfo Hdf5File::info(const std::string& dataset) const {
  silence_library();
  Hdf5Handle set(H5Dopen2(file_.id(), dataset.c_str(), H5P_DEFAULT));
  if (!set.valid()) fail(dataset, "no such dataset");
  Hdf5Handle space(H5Dget_space(set.id()));
  const int rank = H5Sget_simple_extent_ndims(space.id());
  if (rank < 0) fail(dataset, "cannot read the dataset's shape");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  Hdf5DatasetInfo result;
  result.dimensions.assign(dims.begin(), dims.end());
  Hdf5Handle type(H5Dget_type(set.id()));
  const H5T_class_t type_class = H5Tget_class(type.id());
  const std::size_t size = H5Tget_size(type.id());
  if (type_class == H5T_FLOAT) {
    result.element = size == 4 ? Hdf5Element::float32 : Hdf5Element::float64;
  } else if (type_class == H5T_INTEGER) {
    const bool is_signed = H5Tget_sign(type.id()) == H5T_SGN_2;
    if (size == 1 && !is_signed) result.element = Hdf5Element::uint8;
    else if (size == 2 && is_signed) result.element = Hdf5Element::int16;
    else if (size == 4 && is_signed) result.element = Hdf5Element::int32;
    else if (size == 8 && is_signed) result.element = Hdf5Element::int64;
    else fail(dataset, "an integer type flumelab does not store (" + std::to_string(size) + " bytes)");
  } else {
    fail(dataset, "not a numeric dataset");
  }
  return result;
}

void Hdf5File::read(const std::string& dataset, Hdf5Element element, void* data) const {
  silence_library();
  Hdf5Handle set(H5Dopen2(file_.id(), dataset.c_str(), H5P_DEFAULT));
  if (!set.valid()) fail(dataset, "no such dataset");
  if (H5Dread(set.id(), memory_type(element), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(dataset, "cannot read the dataset");
}

std::vector<double> Hdf5File::read_doubles(const std::string& dataset) const {
  const Hdf5DatasetInfo shape = info(dataset);
  std::vector<double> values(shape.elements());
  if (!values.empty()) read(dataset, Hdf5Element::float64, values.data());
  return values;
}

std::string Hdf5File::read_string(const std::string& dataset) const {
  silence_library();
  Hdf5Handle set(H5Dopen2(file_.id(), dataset.c_str(), H5P_DEFAULT));
  if (!set.valid()) fail(dataset, "no such dataset");
  Hdf5Handle type = utf8_string_type();
  char* pointer = nullptr;
  if (H5Dread(set.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &pointer) < 0) fail(dataset, "cannot read the text");
  std::string text = pointer ? pointer : "";
  H5free_memory(pointer);
  return text;
}

namespace {

Hdf5Handle open_object(const Hdf5File& file, const std::string& object) {
  Hdf5Handle handle(H5Oopen(file.id(), object.c_str(), H5P_DEFAULT));
  if (!handle.valid()) throw_hdf5_error(file.path(), object, "no such object");
  return handle;
}

// H5Oopen's identifier is a group's or a dataset's; Hdf5Handle closes it by its type.
void replace_attribute(hid_t object, const std::string& name) {
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
}

}  // namespace

void Hdf5File::set_attribute(const std::string& object, const std::string& name, const std::string& value) {
  silence_library();
  Hdf5Handle target = open_object(*this, object);
  replace_attribute(target.id(), name);
  Hdf5Handle type = utf8_string_type();
  Hdf5Handle space(H5Screate(H5S_SCALAR));
  Hdf5Handle attribute(H5Acreate2(target.id(), name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT));
  const char* pointer = value.c_str();
  if (!attribute.valid() || H5Awrite(attribute.id(), type.id(), &pointer) < 0)
    fail(object, "cannot write the attribute " + name);
}

void Hdf5File::set_attribute(const std::string& object, const std::string& name, double value) {
  silence_library();
  Hdf5Handle target = open_object(*this, object);
  replace_attribute(target.id(), name);
  Hdf5Handle space(H5Screate(H5S_SCALAR));
  Hdf5Handle attribute(H5Acreate2(target.id(), name.c_str(), H5T_IEEE_F64LE, space.id(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attribute.valid() || H5Awrite(attribute.id(), H5T_NATIVE_DOUBLE, &value) < 0)
    fail(object, "cannot write the attribute " + name);
}

void Hdf5File::set_attribute(const std::string& object, const std::string& name, const std::vector<std::string>& values) {
  silence_library();
  Hdf5Handle target = open_object(*this, object);
  replace_attribute(target.id(), name);
  Hdf5Handle type = utf8_string_type();
  const hsize_t count = values.size();
  Hdf5Handle space(H5Screate_simple(1, &count, nullptr));
  Hdf5Handle attribute(H5Acreate2(target.id(), name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT));
  std::vector<const char*> pointers;
  for (const auto& v : values) pointers.push_back(v.c_str());
  if (!attribute.valid() || (count > 0 && H5Awrite(attribute.id(), type.id(), pointers.data()) < 0))
    fail(object, "cannot write the attribute " + name);
}

bool Hdf5File::has_attribute(const std::string& object, const std::string& name) const {
  silence_library();
  if (!exists(object)) return false;
  Hdf5Handle target = open_object(*this, object);
  return H5Aexists(target.id(), name.c_str()) > 0;
}

std::string Hdf5File::string_attribute(const std::string& object, const std::string& name) const {
  silence_library();
  Hdf5Handle target = open_object(*this, object);
  Hdf5Handle attribute(H5Aopen(target.id(), name.c_str(), H5P_DEFAULT));
  if (!attribute.valid()) fail(object, "no attribute " + name);
  Hdf5Handle type = utf8_string_type();
  char* pointer = nullptr;
  if (H5Aread(attribute.id(), type.id(), &pointer) < 0) fail(object, "cannot read the attribute " + name);
  std::string text = pointer ? pointer : "";
  H5free_memory(pointer);
  return text;
}

double Hdf5File::number_attribute(const std::string& object, const std::string& name) const {
  silence_library();
  Hdf5Handle target = open_object(*this, object);
  Hdf5Handle attribute(H5Aopen(target.id(), name.c_str(), H5P_DEFAULT));
  if (!attribute.valid()) fail(object, "no attribute " + name);
  double value = 0.0;
  if (H5Aread(attribute.id(), H5T_NATIVE_DOUBLE, &value) < 0) fail(object, "cannot read the attribute " + name);
  return value;
}

std::vector<std::string> Hdf5File::string_list_attribute(const std::string& object, const std::string& name) const {
  silence_library();
  Hdf5Handle target = open_object(*this, object);
  Hdf5Handle attribute(H5Aopen(target.id(), name.c_str(), H5P_DEFAULT));
  if (!attribute.valid()) fail(object, "no attribute " + name);
  Hdf5Handle space(H5Aget_space(attribute.id()));
  const hssize_t count = H5Sget_simple_extent_npoints(space.id());
  if (count < 0) fail(object, "cannot read the attribute " + name);
  std::vector<char*> pointers(static_cast<std::size_t>(count), nullptr);
  Hdf5Handle type = utf8_string_type();
  if (count > 0 && H5Aread(attribute.id(), type.id(), pointers.data()) < 0)
    fail(object, "cannot read the attribute " + name);
  std::vector<std::string> values;
  for (char* p : pointers) {
    values.emplace_back(p ? p : "");
    H5free_memory(p);
  }
  return values;
}

void Hdf5File::external_link(const std::string& link, const std::string& target_file, const std::string& object) {
  silence_library();
  const std::size_t slash = link.rfind('/');
  if (slash != std::string::npos && slash > 0) make_group(link.substr(0, slash));
  if (H5Lcreate_external(target_file.c_str(), object.c_str(), file_.id(), link.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0)
    fail(link, "cannot create the link to " + target_file + ":" + object);
}

void Hdf5File::flush() {
  silence_library();
  if (H5Fflush(file_.id(), H5F_SCOPE_GLOBAL) < 0) fail("", "cannot write the file to disk");
}

void Hdf5File::close() {
  silence_library();
  if (!file_.valid()) return;
  // H5Fclose writes what is left in the library's caches: a full disk shows here.
  if (H5Fclose(file_.release()) < 0) fail("", "cannot close the file (a full disk?)");
}

}  // namespace flumelab
