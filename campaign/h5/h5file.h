// A small RAII wrapper over the HDF5 C API: files, groups, scalar attributes and datasets.
// Only campaign/h5/ includes hdf5.h (the h5*.cpp files); everything else sees this header.
//
// Errors: every failing HDF5 call throws std::runtime_error naming the object and HDF5's own
// innermost reason; HDF5's automatic printing of its error stack is switched off.
// Files use HDF5's default (oldest compatible) format so h5py 3.7 and h5dump 1.10 read them.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ss::h5 {

// An HDF5 identifier (hid_t, which is int64_t since HDF5 1.10; checked in h5file.cpp).
using Id = std::int64_t;

// The linked HDF5 library's version, e.g. "1.10.8".
std::string LibraryVersion();

// True if path is an HDF5 file in which every group, attribute and dataset can be read back.
// False for a missing, empty, truncated or garbage file. Never throws, never prints, never
// crashes: the read is done by a child process of this executable (h5_check_process.cpp),
// because HDF5 1.10.8 itself crashes on some damaged files. It reads every byte of every
// dataset, so it costs about one full read of the file (and `then` may read it again: a run
// file's content digest does).
// With `then`, it then opens the file here and calls then(root), so that a caller reads what it
// needs (a run file's status); if then throws, the answer is false.
class Group;
bool IsReadableHdf5(const std::string& path, const std::function<void(const Group& root)>& then = {}) noexcept;

// How a dataset is laid out in the file. Compressed: chunks of whole rows (first dimension) of
// about 256 KiB, shuffled and deflated, for datasets of 16 KiB or more (below that the chunk
// index costs more than compression saves); a reader sees the same values either way.
enum class Storage { kContiguous, kCompressed };

// A group in an open file. Names may be paths relative to this group ("runs/abc").
class Group {
 public:
  Group(Group&& other) noexcept;
  Group& operator=(Group&& other) noexcept;
  Group(const Group&) = delete;
  Group& operator=(const Group&) = delete;
  ~Group();

  Group CreateGroup(const std::string& name);
  Group OpenGroup(const std::string& name) const;

  // Whether a link with this name exists. Safe for paths whose intermediate groups are missing.
  bool Has(const std::string& name) const;

  // Names of the links in this group, sorted.
  std::vector<std::string> Children() const;

  // Unlinks name. HDF5 does not give the space back; h5repack would.
  void Remove(const std::string& name);

  // Copies the object `name` of source (a group with all below it) to the same name here.
  // Fails as a full disk would ("No space left on device") before it starts when the file's
  // file system has less than twice the object's size free (see h5file.cpp: HDF5 1.10.8 crashes
  // when the disk fills during a copy).
  void CopyFrom(const Group& source, const std::string& name);

  // Copies every attribute of source here, each with its stored type and shape, replacing
  // one of the same name (h5_attributes.cpp).
  void CopyAttributesFrom(const Group& source);
  // A string attribute of the dataset `dataset` here, beside its unit (h5_attributes.cpp).
  void SetDatasetAttr(const std::string& dataset, const std::string& name, const std::string& value);

  // Scalar attributes; setting one that exists replaces it (whatever its old type).
  // Strings are stored as variable-length UTF-8, which h5py reads back as str.
  void SetAttr(const std::string& name, double value);
  void SetAttr(const std::string& name, std::int64_t value);
  void SetAttr(const std::string& name, int value);
  void SetAttr(const std::string& name, const std::string& value);
  void SetAttr(const std::string& name, const char* value);  // so a literal does not become bool

  // Reading converts between numeric types, but GetAttrInt refuses a floating-point attribute
  // rather than truncating it. GetAttrString reads fixed- and variable-length strings.
  double GetAttrDouble(const std::string& name) const;
  std::int64_t GetAttrInt(const std::string& name) const;
  std::string GetAttrString(const std::string& name) const;
  bool HasAttr(const std::string& name) const;
  void RemoveAttr(const std::string& name);
  std::vector<std::string> AttrNames() const;  // sorted

  // Datasets: dims empty means 1-D of data.size(); otherwise the product of dims must equal
  // data.size() (row-major) or std::invalid_argument is thrown. Zero-length data is fine.
  // Every dataset gets a string attribute "unit". Writing over an existing name throws.
  void WriteDataset(const std::string& name, const std::vector<double>& data, const std::string& unit,
                    const std::vector<std::uint64_t>& dims = {}, Storage storage = Storage::kContiguous);
  void WriteDataset(const std::string& name, const std::vector<float>& data, const std::string& unit,
                    const std::vector<std::uint64_t>& dims = {}, Storage storage = Storage::kContiguous);
  void WriteDataset(const std::string& name, const std::vector<std::int64_t>& data, const std::string& unit,
                    const std::vector<std::uint64_t>& dims = {}, Storage storage = Storage::kContiguous);
  void WriteDataset(const std::string& name, const std::vector<std::int32_t>& data, const std::string& unit,
                    const std::vector<std::uint64_t>& dims = {}, Storage storage = Storage::kContiguous);

  // 1-D variable-length UTF-8 strings (h5py reads them as str, or bytes before .asstr()).
  void WriteDataset(const std::string& name, const std::vector<std::string>& data, const std::string& unit);
  // A scalar float64 dataset (h5py: f[name][()]).
  void WriteScalar(const std::string& name, double value, const std::string& unit);
  std::vector<std::string> ReadStrings(const std::string& name) const;

  // Readers return all values flattened row-major and convert through HDF5 (an int32 dataset
  // reads as int64 or double). A value that does not fit the requested type throws instead of
  // being clamped, and the integer readers refuse floating-point datasets.
  std::vector<double> ReadDoubles(const std::string& name) const;
  std::vector<float> ReadFloats(const std::string& name) const;
  std::vector<std::int64_t> ReadInt64s(const std::string& name) const;
  std::vector<std::int32_t> ReadInt32s(const std::string& name) const;
  std::vector<std::uint64_t> DatasetDims(const std::string& name) const;
  std::string DatasetUnit(const std::string& name) const;

  // FNV-1a 64 (16 hex digits) of everything below this group: the names, types, shapes and
  // values of every attribute and dataset, except this group's attribute `except_attribute`.
  // The same content gives the same digest however it is stored (h5_digest.cpp).
  std::string ContentDigest(const std::string& except_attribute = "") const;

  // This group's path in the file, e.g. "/runs/abc".
  std::string Path() const;

  // What is stored, for a description of the layout to be checked against (h5_inspect.cpp):
  // whether the link `name` leads to a group, and the type of an attribute here or of a dataset
  // as "float64", "float32", "int64", "int32", "string" (fixed or variable length) or "other".
  bool IsGroup(const std::string& name) const;
  std::string AttrType(const std::string& name) const;
  std::string DatasetType(const std::string& name) const;

 private:
  friend class File;
  friend bool IsReadableHdf5(const std::string&, const std::function<void(const Group&)>&) noexcept;
  explicit Group(Id id);

  Id m_id = -1;
};

// HDF5 locks the files it opens: a writer keeps everyone else out, readers keep writers out,
// each for as long as it holds the file open. Opening a file so held throws this.
class FileLocked : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An open HDF5 file. Closing it (explicitly or by the destructor) also closes every group still
// open in it, so once Close() returns the file is complete on disk (not fsynced) and a group
// handle left over only throws.
class File {
 public:
  static File Create(const std::string& path);  // truncates an existing file
  // While another process holds the file locked, these try again for up to wait_seconds, then
  // throw FileLocked.
  static File OpenReadOnly(const std::string& path, double wait_seconds = 0);
  static File OpenReadWrite(const std::string& path, double wait_seconds = 0);

  File(File&& other) noexcept;
  File& operator=(File&& other) noexcept;
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File();

  // Writes HDF5's buffers to the operating system (no fsync).
  void Flush();
  void Close();
  bool IsOpen() const { return m_id >= 0; }
  const std::string& Path() const { return m_path; }

  Group Root();

 private:
  File(Id id, std::string path);

  Id m_id = -1;
  std::string m_path;
};

}  // namespace ss::h5
