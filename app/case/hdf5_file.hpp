// A thin RAII layer over the serial HDF5 C library: files, groups, datasets and attributes, with
// every failure reported as Hdf5Error naming the file, the object and what went wrong (the
// library's own error stack is silenced and its innermost message kept).
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace flumelab {

class Hdf5Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Owns one HDF5 identifier and closes it with the matching H5*close.
class Hdf5Handle {
 public:
  Hdf5Handle() = default;
  explicit Hdf5Handle(hid_t id) : id_(id) {}
  ~Hdf5Handle() { reset(); }
  Hdf5Handle(Hdf5Handle&& other) noexcept : id_(other.id_) { other.id_ = -1; }
  Hdf5Handle& operator=(Hdf5Handle&& other) noexcept;
  Hdf5Handle(const Hdf5Handle&) = delete;
  Hdf5Handle& operator=(const Hdf5Handle&) = delete;
  hid_t id() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset();
  // Gives the identifier up without closing it.
  hid_t release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }

 private:
  hid_t id_ = -1;
};

// The element types flumelab stores (native byte order in memory, little-endian IEEE in files).
enum class Hdf5Element { float64, float32, int16, int32, int64, uint8 };

struct Hdf5DatasetInfo {
  Hdf5Element element = Hdf5Element::float64;
  std::vector<std::uint64_t> dimensions;
  std::uint64_t elements() const;
};

class Hdf5File {
 public:
  // create: a new file (truncating one of that name). open: an existing file, read-only or for writing.
  static Hdf5File create(const std::string& path);
  static Hdf5File open(const std::string& path, bool writable = false);
  const std::string& path() const { return path_; }
  hid_t id() const { return file_.id(); }

  // Creates `group` and its parents ("/probes/wave_gauges") when missing.
  void make_group(const std::string& group);
  bool exists(const std::string& object) const;
  // The names of a group's members, in name order.
  std::vector<std::string> members(const std::string& group) const;

  // A dataset of `dimensions` (row-major); `compress`: chunked, shuffled and deflated; `extendible`:
  // chunked with an unlimited first dimension (a series more rows can be appended to).
  void write(const std::string& dataset, Hdf5Element element, const std::vector<std::uint64_t>& dimensions,
             const void* data, bool compress = false, bool extendible = false);
  void write_doubles(const std::string& dataset, const std::vector<double>& values,
                     const std::vector<std::uint64_t>& dimensions = {}, bool extendible = false);
  void write_string(const std::string& dataset, const std::string& text);

  Hdf5DatasetInfo info(const std::string& dataset) const;
  // Reads a whole dataset converted to `element`; the buffer must hold info().elements() values.
  void read(const std::string& dataset, Hdf5Element element, void* data) const;
  std::vector<double> read_doubles(const std::string& dataset) const;
  std::string read_string(const std::string& dataset) const;

  // Attributes of any object (group or dataset).
  void set_attribute(const std::string& object, const std::string& name, const std::string& value);
  void set_attribute(const std::string& object, const std::string& name, double value);
  void set_attribute(const std::string& object, const std::string& name, const std::vector<std::string>& values);
  bool has_attribute(const std::string& object, const std::string& name) const;
  std::string string_attribute(const std::string& object, const std::string& name) const;
  double number_attribute(const std::string& object, const std::string& name) const;
  std::vector<std::string> string_list_attribute(const std::string& object, const std::string& name) const;

  // `link` (a path in this file) points to `object` in the file `target_file` (a path relative to
  // this file's folder, as HDF5 resolves it).
  void external_link(const std::string& link, const std::string& target_file, const std::string& object);

  // Writes everything to the file (H5Fflush); close() also reports errors a destructor cannot.
  void flush();
  void close();

 private:
  Hdf5File(std::string path, Hdf5Handle file) : path_(std::move(path)), file_(std::move(file)) {}
  [[noreturn]] void fail(const std::string& object, const std::string& what) const;
  std::string path_;
  Hdf5Handle file_;
};

// Throws Hdf5Error "path: object: what: <the library's innermost message>".
[[noreturn]] void throw_hdf5_error(const std::string& path, const std::string& object, const std::string& what);

// Call first in main(), before any other HDF5 call. At exit, HDF5 1.10.8 closes the files still open,
// and one whose H5Fclose failed (a full disk) is left half closed: closing it again crashes
// (SIGSEGV in H5F__close_cb instead of flumelab's exit 1). flumelab closes every file it opens
// itself, so the library's exit handler has nothing to do, and this turns it off.
void keep_hdf5_exit_handler_off();

}  // namespace flumelab
