// See h5file.h for the contract. The whole-file check is in h5_readable.cpp.
#include "campaign/h5/h5file.h"

#include <hdf5.h>
#include <sys/statvfs.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <utility>

#include "campaign/durable/atomic_file.h"
#include "campaign/h5/h5_detail.h"

static_assert(std::is_same_v<hid_t, std::int64_t>, "h5file.h stores hid_t as std::int64_t");
static_assert(sizeof(hsize_t) == sizeof(std::uint64_t), "dims are passed as std::uint64_t");

namespace ss::h5 {
namespace detail {

// HDF5 prints its whole error stack to stderr by default; we report errors as exceptions instead.
void SilenceErrorPrinting() {
  thread_local const bool silenced = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)silenced;
}

herr_t KeepInnermost(unsigned depth, const H5E_error2_t* error, void* out) {
  // Walking upward, depth 0 is the innermost entry: the most specific reason.
  if (depth == 0 && error->desc != nullptr) {
    *static_cast<std::string*>(out) = error->desc;
  }
  return 0;
}

// Must run before any other HDF5 call, since each API call clears the error stack.
std::string TakeReason() {
  std::string reason;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, KeepInnermost, &reason);
  H5Eclear2(H5E_DEFAULT);
  return reason.empty() ? "" : " (" + reason + ")";
}

[[noreturn]] void Fail(const std::string& what) {
  std::string reason = TakeReason();
  throw std::runtime_error("h5: " + what + reason);
}

std::string PathOf(hid_t id) {
  ssize_t size = H5Iget_name(id, nullptr, 0);
  if (size <= 0) {
    return "?";
  }
  std::string path(std::size_t(size) + 1, '\0');
  H5Iget_name(id, &path[0], path.size());
  path.resize(std::size_t(size));
  return path;
}

// "'x' in /runs/abc", for messages.
std::string Where(hid_t loc, const std::string& name) { return "'" + name + "' in " + PathOf(loc); }

// Fail("cannot open group", loc, "abc") throws "h5: cannot open group 'abc' in /runs (reason)".
[[noreturn]] void Fail(const std::string& what, hid_t loc, const std::string& name) {
  std::string reason = TakeReason();
  std::string place = name.empty() ? PathOf(loc) : Where(loc, name);
  throw std::runtime_error("h5: " + what + " " + place + reason);
}

void CloseGroupId(hid_t& id) {
  if (id >= 0) {
    if (H5Iis_valid(id) > 0) H5Gclose(id);  // a strong close of the file may have closed it already
    id = -1;
  }
}

hid_t CreateAccessList() {
  // Strong close: closing the file closes every object in it, so Close() means closed.
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  if (fapl < 0 || H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG) < 0) {
    Fail("cannot create a file access list");
  }
  return fapl;
}

// Collects names for H5Literate and H5Aiterate2. No C++ exception may cross HDF5's C frames.
herr_t CollectName(const char* name, void* out) {
  try {
    static_cast<std::vector<std::string>*>(out)->push_back(name);
    return 0;
  } catch (...) {
    return -1;
  }
}

herr_t CollectLinkName(hid_t, const char* name, const H5L_info_t*, void* out) { return CollectName(name, out); }

herr_t CollectAttrName(hid_t, const char* name, const H5A_info_t*, void* out) { return CollectName(name, out); }

std::vector<std::string> LinkNames(hid_t group) {
  std::vector<std::string> names;
  if (H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, CollectLinkName, &names) < 0) {
    Fail("cannot list the links in", group);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> AttributeNames(hid_t obj) {
  std::vector<std::string> names;
  if (H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, nullptr, CollectAttrName, &names) < 0) {
    Fail("cannot list the attributes of", obj);
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace detail

using namespace detail;

namespace {

const char* const kUnitAttr = "unit";

// ---- attributes, on any object (group or dataset)

void DeleteAttrIfPresent(hid_t obj, const std::string& name) {
  htri_t exists = H5Aexists(obj, name.c_str());
  if (exists < 0 || (exists > 0 && H5Adelete(obj, name.c_str()) < 0)) {
    Fail("cannot replace attribute", obj, name);
  }
}

void WriteScalarAttr(hid_t obj, const std::string& name, hid_t fileType, hid_t memType, const void* value) {
  DeleteAttrIfPresent(obj, name);
  Owned space(H5Screate(H5S_SCALAR), H5Sclose);
  Owned attr(H5Acreate2(obj, name.c_str(), fileType, space.Get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!space.Valid() || !attr.Valid() || H5Awrite(attr.Get(), memType, value) < 0) {
    Fail("cannot write attribute", obj, name);
  }
}

// Variable-length UTF-8: h5py 3 reads it as str (fixed-length comes back as bytes), and its
// text lives in the global heap, so long texts (a sweep spec) escape the 64 KiB attribute limit.
hid_t CreateStringType() {
  hid_t type = H5Tcopy(H5T_C_S1);
  if (type < 0 || H5Tset_size(type, H5T_VARIABLE) < 0 || H5Tset_cset(type, H5T_CSET_UTF8) < 0) {
    Fail("cannot create a string type");
  }
  return type;
}

void WriteStringAttr(hid_t obj, const std::string& name, const std::string& value) {
  if (value.find('\0') != std::string::npos) {
    // A variable-length string ends at its first NUL; refuse rather than cut it silently.
    throw std::invalid_argument("h5: string attribute '" + name + "' contains a NUL byte");
  }
  Owned type(CreateStringType(), H5Tclose);
  const char* text = value.c_str();
  WriteScalarAttr(obj, name, type.Get(), type.Get(), &text);
}

// Opens an attribute that must hold exactly one value of the given class.
Owned OpenScalarAttr(hid_t obj, const std::string& name, bool (*classOk)(H5T_class_t), const char* expected) {
  Owned attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.Valid()) {
    Fail("no attribute", obj, name);
  }
  Owned type(H5Aget_type(attr.Get()), H5Tclose);
  Owned space(H5Aget_space(attr.Get()), H5Sclose);
  if (!type.Valid() || !space.Valid()) {
    Fail("cannot inspect attribute", obj, name);
  }
  if (!classOk(H5Tget_class(type.Get())) || H5Sget_simple_extent_npoints(space.Get()) != 1) {
    throw std::runtime_error("h5: attribute " + Where(obj, name) + " is not a single " + expected);
  }
  return attr;
}

bool IsNumber(H5T_class_t c) { return c == H5T_INTEGER || c == H5T_FLOAT; }
bool IsInteger(H5T_class_t c) { return c == H5T_INTEGER; }
bool IsString(H5T_class_t c) { return c == H5T_STRING; }

template <typename T>
T ReadNumberAttr(hid_t obj, const std::string& name, hid_t memType, bool integerOnly) {
  Owned attr = OpenScalarAttr(obj, name, integerOnly ? IsInteger : IsNumber, integerOnly ? "integer" : "number");
  T value{};
  if (H5Aread(attr.Get(), memType, &value) < 0) {
    Fail("cannot read attribute", obj, name);
  }
  return value;
}

std::string ReadStringAttr(hid_t obj, const std::string& name) {
  Owned attr = OpenScalarAttr(obj, name, IsString, "string");
  Owned fileType(H5Aget_type(attr.Get()), H5Tclose);
  htri_t variable = H5Tis_variable_str(fileType.Get());
  if (variable < 0) {
    Fail("cannot inspect attribute", obj, name);
  }
  if (variable > 0) {
    Owned memType(CreateStringType(), H5Tclose);
    char* text = nullptr;
    if (H5Aread(attr.Get(), memType.Get(), &text) < 0) {
      Fail("cannot read attribute", obj, name);
    }
    std::string value = text != nullptr ? text : "";
    H5free_memory(text);
    return value;
  }

  // Fixed length, as other writers (numpy bytes, h5dump imports) may leave it.
  std::string value(H5Tget_size(fileType.Get()), '\0');
  if (!value.empty() && H5Aread(attr.Get(), fileType.Get(), &value[0]) < 0) {
    Fail("cannot read attribute", obj, name);
  }
  value.resize(std::min(value.size(), value.find('\0')));
  if (H5Tget_strpad(fileType.Get()) == H5T_STR_SPACEPAD) {
    value.erase(value.find_last_not_of(' ') + 1);
  }
  return value;
}

// ---- datasets

// Chunks of whole rows of about this size: big enough for deflate to work well, small enough
// that reading a few samples does not inflate the whole dataset.
const std::size_t kChunkBytes = std::size_t(256) << 10;
// zlib's level. On a real run's series (20001 samples) level 4 gives 485 KB against 1531 KB
// contiguous, in 26 ms against 2 ms; level 1 gives 499 KB in 23 ms, level 6 481 KB in 31 ms.
const unsigned kDeflateLevel = 4;
// Below this a chunk index (a B-tree node of a few KiB in the oldest format) costs more than
// compression saves: a short run's series stay contiguous.
const std::size_t kMinCompressedBytes = std::size_t(16) << 10;

// Shuffle + deflate in chunks of whole rows, for a dataset of at least kMinCompressedBytes.
hid_t CreateDatasetList(const std::vector<hsize_t>& shape, hid_t fileType, Storage storage) {
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (dcpl < 0) {
    Fail("cannot create a dataset creation list");
  }
  hsize_t rowBytes = H5Tget_size(fileType);
  for (std::size_t i = 1; i < shape.size(); ++i) {
    rowBytes *= shape[i];
  }
  if (storage == Storage::kContiguous || shape.empty() || rowBytes == 0 || rowBytes * shape[0] < kMinCompressedBytes) {
    return dcpl;
  }
  std::vector<hsize_t> chunk = shape;
  chunk[0] = std::clamp<hsize_t>(kChunkBytes / rowBytes, 1, shape[0]);
  if (H5Pset_chunk(dcpl, int(chunk.size()), chunk.data()) < 0 || H5Pset_shuffle(dcpl) < 0 ||
      H5Pset_deflate(dcpl, kDeflateLevel) < 0) {
    H5Pclose(dcpl);
    Fail("cannot set up compression");
  }
  return dcpl;
}

void WriteArray(hid_t loc, const std::string& name, const void* data, std::size_t size, hid_t memType, hid_t fileType,
                const std::string& unit, const std::vector<std::uint64_t>& dims,
                Storage storage = Storage::kContiguous) {
  std::vector<hsize_t> shape(dims.begin(), dims.end());
  if (shape.empty()) {
    shape.push_back(size);
  }
  std::uint64_t count = 1;
  for (hsize_t d : shape) {
    count *= d;
  }
  if (count != size || shape.size() > H5S_MAX_RANK) {
    throw std::invalid_argument("h5: dataset " + Where(loc, name) + " has " + std::to_string(size) +
                                " values, which do not fit its dims");
  }

  Owned space(H5Screate_simple(int(shape.size()), shape.data(), nullptr), H5Sclose);
  if (!space.Valid()) {
    Fail("cannot describe dataset", loc, name);
  }
  Owned dcpl(CreateDatasetList(shape, fileType, storage), H5Pclose);
  Owned dataset(H5Dcreate2(loc, name.c_str(), fileType, space.Get(), H5P_DEFAULT, dcpl.Get(), H5P_DEFAULT), H5Dclose);
  if (!dataset.Valid()) {
    Fail("cannot create dataset", loc, name);
  }
  // An empty vector may have no buffer at all, and there is nothing to write.
  if (size > 0 && H5Dwrite(dataset.Get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    Fail("cannot write dataset", loc, name);
  }
  WriteStringAttr(dataset.Get(), kUnitAttr, unit);
}

// HDF5 clamps a value that does not fit the memory type (int64 -> int32, 1e300 -> float) and
// carries on. Abort instead, except for an infinity, which converts to the same infinity.
H5T_conv_ret_t RefuseOutOfRange(H5T_conv_except_t except, hid_t sourceType, hid_t, void* source, void*, void*) {
  if (except != H5T_CONV_EXCEPT_RANGE_HI && except != H5T_CONV_EXCEPT_RANGE_LOW) {
    return H5T_CONV_UNHANDLED;  // precision loss (int64 -> double), NaN and infinities
  }
  if (H5Tequal(sourceType, H5T_NATIVE_DOUBLE) > 0) {
    double value;
    std::memcpy(&value, source, sizeof value);
    if (std::isinf(value)) {
      return H5T_CONV_UNHANDLED;
    }
  }
  return H5T_CONV_ABORT;
}

hid_t OpenDataset(hid_t loc, const std::string& name) {
  hid_t dataset = H5Dopen2(loc, name.c_str(), H5P_DEFAULT);
  if (dataset < 0) {
    Fail("no dataset", loc, name);
  }
  return dataset;
}

template <typename T>
std::vector<T> ReadArray(hid_t loc, const std::string& name, hid_t memType) {
  Owned dataset(OpenDataset(loc, name), H5Dclose);
  Owned fileType(H5Dget_type(dataset.Get()), H5Tclose);
  Owned space(H5Dget_space(dataset.Get()), H5Sclose);
  if (!fileType.Valid() || !space.Valid()) {
    Fail("cannot inspect dataset", loc, name);
  }
  H5T_class_t storedClass = H5Tget_class(fileType.Get());
  if (storedClass != H5T_INTEGER && storedClass != H5T_FLOAT) {
    throw std::runtime_error("h5: dataset " + Where(loc, name) + " does not hold numbers");
  }
  if (std::is_integral_v<T> && storedClass == H5T_FLOAT) {
    throw std::runtime_error("h5: dataset " + Where(loc, name) +
                             " holds floating-point values; read it as doubles or floats");
  }

  hssize_t count = H5Sget_simple_extent_npoints(space.Get());
  if (count < 0) {
    Fail("cannot inspect dataset", loc, name);
  }
  std::vector<T> values(static_cast<std::size_t>(count));
  if (values.empty()) {
    return values;
  }
  Owned transfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  if (!transfer.Valid() || H5Pset_type_conv_cb(transfer.Get(), RefuseOutOfRange, nullptr) < 0) {
    Fail("cannot create a transfer list");
  }
  if (H5Dread(dataset.Get(), memType, H5S_ALL, H5S_ALL, transfer.Get(), values.data()) < 0) {
    Fail("cannot convert dataset", loc, name);
  }
  return values;
}

// ---- room for a copy

// What one object and all below it occupy in its file: object headers and dataset storage.
std::uint64_t StoredBytes(hid_t loc, const std::string& name) {
  std::uint64_t bytes = 0;
  const auto add = [](hid_t obj, const char* member, const H5O_info_t* info, void* out) -> herr_t {
    auto& total = *static_cast<std::uint64_t*>(out);
    total += info->hdr.space.total;
    if (info->type == H5O_TYPE_DATASET) {
      Owned dataset(H5Dopen2(obj, member, H5P_DEFAULT), H5Dclose);
      if (!dataset.Valid()) {
        return -1;
      }
      total += H5Dget_storage_size(dataset.Get());
    }
    return 0;
  };
  if (H5Ovisit_by_name2(loc, name.c_str(), H5_INDEX_NAME, H5_ITER_NATIVE, add, &bytes, H5O_INFO_BASIC | H5O_INFO_HDR,
                        H5P_DEFAULT) < 0) {
    Fail("cannot measure", loc, name);
  }
  return bytes;
}

// HDF5 1.10.8 crashes (SIGSEGV in H5T_close_real, from H5Ocopy) when the disk fills during a
// copy, where every other write fails cleanly. So a copy starts only with room for twice what it
// copies, plus the metadata flushed when the file closes; else it fails as a full disk would.
void RequireSpaceToCopy(hid_t source, const std::string& name, hid_t destination) {
  const std::uint64_t kCloseMarginBytes = 64 << 10;
  const std::uint64_t needed = 2 * StoredBytes(source, name) + kCloseMarginBytes;
  ssize_t size = H5Fget_name(destination, nullptr, 0);
  std::string file(std::size_t(std::max<ssize_t>(size, 0)) + 1, '\0');
  if (size <= 0 || H5Fget_name(destination, &file[0], file.size()) < 0) {
    Fail("cannot name the file of", destination);
  }
  file.resize(std::size_t(size));
  const std::string folder = DirectoryOf(file);
  struct statvfs fs {};
  if (::statvfs(folder.c_str(), &fs) != 0) {
    return;  // no answer: let HDF5 try
  }
  const std::uint64_t available = std::uint64_t(fs.f_bavail) * fs.f_frsize;
  if (available < needed) {
    throw std::runtime_error("h5: copying '" + name + "' into " + file + " needs " + std::to_string(needed) +
                             " bytes, " + std::to_string(available) + " are free: " + std::strerror(ENOSPC));
  }
}

}  // namespace

// ---- free functions

std::string LibraryVersion() {
  SilenceErrorPrinting();
  unsigned major = 0, minor = 0, release = 0;
  if (H5get_libversion(&major, &minor, &release) < 0) {
    Fail("cannot get the library version");
  }
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(release);
}

// ---- Group

Group::Group(Id id) : m_id(id) {}

Group::Group(Group&& other) noexcept : m_id(std::exchange(other.m_id, -1)) {}

Group& Group::operator=(Group&& other) noexcept {
  if (this != &other) {
    CloseGroupId(m_id);
    m_id = std::exchange(other.m_id, -1);
  }
  return *this;
}

Group::~Group() { CloseGroupId(m_id); }

Group Group::CreateGroup(const std::string& name) {
  hid_t id = H5Gcreate2(m_id, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (id < 0) {
    Fail("cannot create group", m_id, name);
  }
  return Group(id);
}

Group Group::OpenGroup(const std::string& name) const {
  hid_t id = H5Gopen2(m_id, name.c_str(), H5P_DEFAULT);
  if (id < 0) {
    Fail("no group", m_id, name);
  }
  return Group(id);
}

bool Group::Has(const std::string& name) const {
  // H5Lexists fails, rather than saying no, when a group on the way is missing or is not a
  // group. Walk the path one link at a time, so that no means no and errors still throw.
  std::string prefix = name.rfind('/', 0) == 0 ? "/" : "";
  std::size_t begin = 0;
  bool any = false;
  while (begin <= name.size()) {
    std::size_t end = std::min(name.find('/', begin), name.size());
    std::string part = name.substr(begin, end - begin);
    begin = end + 1;
    if (part.empty()) {
      continue;
    }
    if (any) {
      // The link before this one must lead to a group (a soft link may lead nowhere).
      htri_t resolves = H5Oexists_by_name(m_id, prefix.c_str(), H5P_DEFAULT);
      if (resolves < 0) {
        Fail("cannot look up", m_id, prefix);
      }
      if (resolves == 0) {
        return false;
      }
      Owned parent(H5Oopen(m_id, prefix.c_str(), H5P_DEFAULT), H5Oclose);
      if (!parent.Valid()) {
        Fail("cannot open", m_id, prefix);
      }
      if (H5Iget_type(parent.Get()) != H5I_GROUP) {
        return false;
      }
      prefix += "/";
    }
    prefix += part;
    any = true;
    htri_t exists = H5Lexists(m_id, prefix.c_str(), H5P_DEFAULT);
    if (exists < 0) {
      Fail("cannot look up", m_id, prefix);
    }
    if (exists == 0) {
      return false;
    }
  }
  return any;
}

std::vector<std::string> Group::Children() const { return LinkNames(m_id); }

void Group::Remove(const std::string& name) {
  if (H5Ldelete(m_id, name.c_str(), H5P_DEFAULT) < 0) {
    Fail("cannot remove", m_id, name);
  }
}

void Group::CopyFrom(const Group& source, const std::string& name) {
  RequireSpaceToCopy(source.m_id, name, m_id);
  if (H5Ocopy(source.m_id, name.c_str(), m_id, name.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0) {
    Fail("cannot copy", source.m_id, name);
  }
}

void Group::SetAttr(const std::string& name, double value) {
  WriteScalarAttr(m_id, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void Group::SetAttr(const std::string& name, std::int64_t value) {
  WriteScalarAttr(m_id, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

void Group::SetAttr(const std::string& name, int value) { SetAttr(name, std::int64_t(value)); }

void Group::SetAttr(const std::string& name, const std::string& value) { WriteStringAttr(m_id, name, value); }

void Group::SetAttr(const std::string& name, const char* value) {
  if (value == nullptr) {
    throw std::invalid_argument("h5: string attribute '" + name + "' is a null pointer");
  }
  WriteStringAttr(m_id, name, value);
}

double Group::GetAttrDouble(const std::string& name) const {
  return ReadNumberAttr<double>(m_id, name, H5T_NATIVE_DOUBLE, false);
}

std::int64_t Group::GetAttrInt(const std::string& name) const {
  return ReadNumberAttr<std::int64_t>(m_id, name, H5T_NATIVE_INT64, true);
}

std::string Group::GetAttrString(const std::string& name) const { return ReadStringAttr(m_id, name); }

void Group::RemoveAttr(const std::string& name) {
  if (H5Adelete(m_id, name.c_str()) < 0) {
    Fail("cannot remove attribute", m_id, name);
  }
}

bool Group::HasAttr(const std::string& name) const {
  htri_t exists = H5Aexists(m_id, name.c_str());
  if (exists < 0) {
    Fail("cannot look up attribute", m_id, name);
  }
  return exists > 0;
}

std::vector<std::string> Group::AttrNames() const { return AttributeNames(m_id); }

void Group::WriteDataset(const std::string& name, const std::vector<double>& data, const std::string& unit,
                         const std::vector<std::uint64_t>& dims, Storage storage) {
  WriteArray(m_id, name, data.data(), data.size(), H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, unit, dims, storage);
}

void Group::WriteDataset(const std::string& name, const std::vector<float>& data, const std::string& unit,
                         const std::vector<std::uint64_t>& dims, Storage storage) {
  WriteArray(m_id, name, data.data(), data.size(), H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, unit, dims, storage);
}

void Group::WriteDataset(const std::string& name, const std::vector<std::int64_t>& data, const std::string& unit,
                         const std::vector<std::uint64_t>& dims, Storage storage) {
  WriteArray(m_id, name, data.data(), data.size(), H5T_NATIVE_INT64, H5T_STD_I64LE, unit, dims, storage);
}

void Group::WriteDataset(const std::string& name, const std::vector<std::int32_t>& data, const std::string& unit,
                         const std::vector<std::uint64_t>& dims, Storage storage) {
  WriteArray(m_id, name, data.data(), data.size(), H5T_NATIVE_INT32, H5T_STD_I32LE, unit, dims, storage);
}

void Group::WriteDataset(const std::string& name, const std::vector<std::string>& data, const std::string& unit) {
  std::vector<const char*> texts;
  for (const std::string& text : data) {
    if (text.find('\0') != std::string::npos) {
      throw std::invalid_argument("h5: a string of dataset '" + name + "' contains a NUL byte");
    }
    texts.push_back(text.c_str());
  }
  Owned type(CreateStringType(), H5Tclose);
  WriteArray(m_id, name, texts.data(), texts.size(), type.Get(), type.Get(), unit, {});
}

void Group::WriteScalar(const std::string& name, double value, const std::string& unit) {
  Owned space(H5Screate(H5S_SCALAR), H5Sclose);
  Owned dataset(H5Dcreate2(m_id, name.c_str(), H5T_IEEE_F64LE, space.Get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                H5Dclose);
  if (!space.Valid() || !dataset.Valid() ||
      H5Dwrite(dataset.Get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value) < 0) {
    Fail("cannot write dataset", m_id, name);
  }
  WriteStringAttr(dataset.Get(), kUnitAttr, unit);
}

std::vector<std::string> Group::ReadStrings(const std::string& name) const {
  Owned dataset(OpenDataset(m_id, name), H5Dclose);
  Owned space(H5Dget_space(dataset.Get()), H5Sclose);
  Owned fileType(H5Dget_type(dataset.Get()), H5Tclose);
  if (!space.Valid() || !fileType.Valid() || H5Tis_variable_str(fileType.Get()) <= 0) {
    throw std::runtime_error("h5: dataset " + Where(m_id, name) + " does not hold variable-length strings");
  }
  std::vector<char*> texts(std::size_t(std::max<hssize_t>(0, H5Sget_simple_extent_npoints(space.Get()))));
  Owned memType(CreateStringType(), H5Tclose);
  if (!texts.empty() && H5Dread(dataset.Get(), memType.Get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data()) < 0) {
    Fail("cannot read dataset", m_id, name);
  }
  std::vector<std::string> values(texts.begin(), texts.end());
  if (!texts.empty()) {
    H5Dvlen_reclaim(memType.Get(), space.Get(), H5P_DEFAULT, texts.data());
  }
  return values;
}

std::vector<double> Group::ReadDoubles(const std::string& name) const {
  return ReadArray<double>(m_id, name, H5T_NATIVE_DOUBLE);
}

std::vector<float> Group::ReadFloats(const std::string& name) const {
  return ReadArray<float>(m_id, name, H5T_NATIVE_FLOAT);
}

std::vector<std::int64_t> Group::ReadInt64s(const std::string& name) const {
  return ReadArray<std::int64_t>(m_id, name, H5T_NATIVE_INT64);
}

std::vector<std::int32_t> Group::ReadInt32s(const std::string& name) const {
  return ReadArray<std::int32_t>(m_id, name, H5T_NATIVE_INT32);
}

std::vector<std::uint64_t> Group::DatasetDims(const std::string& name) const {
  Owned dataset(OpenDataset(m_id, name), H5Dclose);
  Owned space(H5Dget_space(dataset.Get()), H5Sclose);
  int rank = space.Valid() ? H5Sget_simple_extent_ndims(space.Get()) : -1;
  if (rank < 0) {
    Fail("cannot inspect dataset", m_id, name);
  }
  std::vector<hsize_t> dims(std::size_t(rank), 0);
  if (rank > 0 && H5Sget_simple_extent_dims(space.Get(), dims.data(), nullptr) < 0) {
    Fail("cannot inspect dataset", m_id, name);
  }
  return std::vector<std::uint64_t>(dims.begin(), dims.end());
}

std::string Group::DatasetUnit(const std::string& name) const {
  Owned dataset(OpenDataset(m_id, name), H5Dclose);
  return ReadStringAttr(dataset.Get(), kUnitAttr);
}

std::string Group::Path() const { return PathOf(m_id); }

// ---- File

File::File(Id id, std::string path) : m_id(id), m_path(std::move(path)) {}

File::File(File&& other) noexcept : m_id(std::exchange(other.m_id, -1)), m_path(std::move(other.m_path)) {}

File& File::operator=(File&& other) noexcept {
  if (this != &other) {
    if (m_id >= 0) {
      H5Fclose(m_id);
    }
    m_id = std::exchange(other.m_id, -1);
    m_path = std::move(other.m_path);
  }
  return *this;
}

File::~File() {
  if (m_id >= 0) {
    H5Fclose(m_id);  // errors cannot leave a destructor; call Close() to see them
  }
}

File File::Create(const std::string& path) {
  SilenceErrorPrinting();
  Owned access(CreateAccessList(), H5Pclose);
  hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.Get());
  if (id < 0) {
    Fail("cannot create file '" + path + "'");
  }
  return File(id, path);
}

namespace {

// H5Fopen, tried again while another process holds the file locked, for up to wait_seconds.
hid_t OpenExisting(const std::string& path, unsigned flags, double wait_seconds) {
  SilenceErrorPrinting();
  Owned access(CreateAccessList(), H5Pclose);
  const char* purpose = flags == H5F_ACC_RDWR ? "writing" : "reading";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_seconds);
  for (;;) {
    hid_t id = H5Fopen(path.c_str(), flags, access.Get());
    if (id >= 0) {
      return id;
    }
    std::string reason = TakeReason();
    if (reason.find("unable to lock") == std::string::npos) {
      throw std::runtime_error("h5: cannot open file '" + path + "' for " + purpose + reason);
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      throw FileLocked("h5: cannot open file '" + path + "' for " + purpose + ": another process has it open" +
                       (flags == H5F_ACC_RDWR ? "" : " for writing") + reason);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace

File File::OpenReadOnly(const std::string& path, double wait_seconds) {
  return File(OpenExisting(path, H5F_ACC_RDONLY, wait_seconds), path);
}

File File::OpenReadWrite(const std::string& path, double wait_seconds) {
  return File(OpenExisting(path, H5F_ACC_RDWR, wait_seconds), path);
}

void File::Flush() {
  if (H5Fflush(m_id, H5F_SCOPE_GLOBAL) < 0) {
    Fail("cannot flush file '" + m_path + "'");
  }
}

void File::Close() {
  if (m_id < 0) {
    return;
  }
  herr_t status = H5Fclose(std::exchange(m_id, -1));
  if (status < 0) {
    Fail("cannot close file '" + m_path + "'");
  }
}

Group File::Root() {
  hid_t id = H5Gopen2(m_id, "/", H5P_DEFAULT);
  if (id < 0) {
    Fail("cannot open the root group of '" + m_path + "'");
  }
  return Group(id);
}

}  // namespace ss::h5
