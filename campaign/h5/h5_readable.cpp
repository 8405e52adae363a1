// IsReadableHdf5: the whole-file check, which reads every group, attribute and dataset back, in
// the checker process (h5_check_process.cpp), then calls `then` in this one.
#include <hdf5.h>
#include <sys/stat.h>

#include <algorithm>
#include <functional>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "campaign/h5/h5_check_process.h"
#include "campaign/h5/h5_detail.h"
#include "campaign/h5/h5file.h"

namespace ss::h5 {

using namespace detail;

namespace {

// Datasets are read in blocks of whole rows of about this size, so that checking a file with a
// large dataset does not need the whole dataset in memory.
const std::size_t kReadBlockBytes = std::size_t(16) << 20;

// Deeper than any archive we write; also stops a damaged file whose links form a loop.
const int kMaxGroupDepth = 64;

// ---- reading a whole file back, for IsReadableHdf5. Every helper throws on the first failure.

// Frees what HDF5 allocated for variable-length values (strings) in a read buffer.
void ReclaimVariableLength(hid_t memType, hid_t memSpace, void* buffer) {
  if (H5Tdetect_class(memType, H5T_VLEN) > 0 || H5Tdetect_class(memType, H5T_STRING) > 0) {
    H5Dvlen_reclaim(memType, memSpace, H5P_DEFAULT, buffer);
  }
}

hid_t NativeTypeOf(hid_t fileType) {
  hid_t memType = H5Tget_native_type(fileType, H5T_DIR_ASCEND);
  if (memType < 0) {
    Fail("cannot map a stored type to memory");
  }
  return memType;
}

void ReadAttributeValues(hid_t obj, const std::string& name) {
  Owned attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
  Owned fileType(H5Aget_type(attr.Get()), H5Tclose);
  Owned space(H5Aget_space(attr.Get()), H5Sclose);
  if (!attr.Valid() || !fileType.Valid() || !space.Valid()) {
    Fail("cannot open attribute", obj, name);
  }
  Owned memType(NativeTypeOf(fileType.Get()), H5Tclose);
  hssize_t count = H5Sget_simple_extent_npoints(space.Get());
  std::size_t size = H5Tget_size(memType.Get());
  if (count < 0 || size == 0) {
    Fail("cannot inspect attribute", obj, name);
  }
  std::vector<unsigned char> buffer(std::size_t(count) * size);
  if (buffer.empty()) {
    return;
  }
  if (H5Aread(attr.Get(), memType.Get(), buffer.data()) < 0) {
    Fail("cannot read attribute", obj, name);
  }
  ReclaimVariableLength(memType.Get(), space.Get(), buffer.data());
}

void ReadAllAttributes(hid_t obj) {
  for (const std::string& name : AttributeNames(obj)) {
    ReadAttributeValues(obj, name);
  }
}

// Reads the dataset in blocks of whole rows (first dimension).
void ReadDatasetValues(hid_t dataset) {
  Owned fileType(H5Dget_type(dataset), H5Tclose);
  Owned space(H5Dget_space(dataset), H5Sclose);
  if (!fileType.Valid() || !space.Valid()) {
    Fail("cannot inspect dataset", dataset);
  }
  Owned memType(NativeTypeOf(fileType.Get()), H5Tclose);
  std::size_t elementSize = H5Tget_size(memType.Get());
  int rank = H5Sget_simple_extent_ndims(space.Get());
  if (rank < 0 || elementSize == 0) {
    Fail("cannot inspect dataset", dataset);
  }
  if (H5Sget_simple_extent_type(space.Get()) == H5S_NULL) {
    return;
  }
  std::vector<hsize_t> dims(std::size_t(std::max(rank, 1)), 1);
  if (rank > 0) {
    H5Sget_simple_extent_dims(space.Get(), dims.data(), nullptr);
  }
  std::size_t rowBytes = elementSize;
  for (std::size_t i = 1; i < dims.size(); ++i) {
    rowBytes *= dims[i];
  }
  if (rowBytes == 0 || dims[0] == 0) {
    return;
  }
  hsize_t rowsPerBlock = std::max<hsize_t>(1, kReadBlockBytes / rowBytes);
  std::vector<unsigned char> buffer(std::size_t(std::min(rowsPerBlock, dims[0])) * rowBytes);

  for (hsize_t first = 0; first < dims[0]; first += rowsPerBlock) {
    std::vector<hsize_t> start(dims.size(), 0);
    std::vector<hsize_t> count = dims;
    start[0] = first;
    count[0] = std::min(rowsPerBlock, dims[0] - first);

    Owned fileSpace(H5Scopy(space.Get()), H5Sclose);
    Owned memSpace(H5Screate_simple(int(count.size()), count.data(), nullptr), H5Sclose);
    if (!fileSpace.Valid() || !memSpace.Valid() ||
        (rank > 0 &&
         H5Sselect_hyperslab(fileSpace.Get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0) ||
        H5Dread(dataset, memType.Get(), rank > 0 ? memSpace.Get() : H5S_ALL, fileSpace.Get(), H5P_DEFAULT,
                buffer.data()) < 0) {
      Fail("cannot read dataset", dataset);
    }
    ReclaimVariableLength(memType.Get(), rank > 0 ? memSpace.Get() : space.Get(), buffer.data());
  }
}

void ReadGroupTree(hid_t group, int depth) {
  if (depth > kMaxGroupDepth) {
    throw std::runtime_error("h5: groups nested too deep at " + PathOf(group));
  }
  ReadAllAttributes(group);
  for (const std::string& name : LinkNames(group)) {
    H5L_info_t link;
    if (H5Lget_info(group, name.c_str(), &link, H5P_DEFAULT) < 0) {
      Fail("cannot inspect link", group, name);
    }
    if (link.type != H5L_TYPE_HARD) {
      continue;  // soft and external links lead to objects stored elsewhere
    }
    Owned object(H5Oopen(group, name.c_str(), H5P_DEFAULT), H5Oclose);
    if (!object.Valid()) {
      Fail("cannot open", group, name);
    }
    switch (H5Iget_type(object.Get())) {
      case H5I_GROUP: ReadGroupTree(object.Get(), depth + 1); break;
      case H5I_DATASET:
        ReadAllAttributes(object.Get());
        ReadDatasetValues(object.Get());
        break;
      case H5I_DATATYPE: ReadAllAttributes(object.Get()); break;
      default: Fail("unknown object", group, name);
    }
  }
}

}  // namespace

namespace detail {

bool ReadsWholeFile(const std::string& path) noexcept {
  try {
    SilenceErrorPrinting();
    Owned access(CreateAccessList(), H5Pclose);
    Owned file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.Get()), H5Fclose);
    Owned root(H5Gopen2(file.Get(), "/", H5P_DEFAULT), H5Gclose);
    if (!file.Valid() || !root.Valid()) {
      return false;
    }
    ReadGroupTree(root.Get(), 0);
    return true;
  } catch (...) {
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
}

}  // namespace detail

namespace {

// A file as it is on disk: which file, its size and when it was last written.
using FileVersion = std::tuple<dev_t, ino_t, off_t, time_t, long>;

bool VersionOf(const std::string& path, FileVersion* version) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return false;
  *version = {st.st_dev, st.st_ino, st.st_size, st.st_mtim.tv_sec, st.st_mtim.tv_nsec};
  return true;
}

// The versions of files the checker found unreadable. Asked again about the same bytes, the
// answer is the same, without the checker: a file on which HDF5 spins takes the whole time
// limit each time, and a campaign asks about its archive three times before it rebuilds it
// (slim copy? campaign archive? in step with the runs?). Any write makes a new version.
std::mutex unreadable_mutex;
std::map<std::string, FileVersion> unreadable;

bool KnownUnreadable(const std::string& path, const FileVersion& version) noexcept {
  try {
    std::lock_guard<std::mutex> lock(unreadable_mutex);
    const auto found = unreadable.find(path);
    return found != unreadable.end() && found->second == version;
  } catch (...) {
    return false;  // no memo: the checker answers
  }
}

void RememberUnreadable(const std::string& path, const FileVersion& version) noexcept {
  try {
    std::lock_guard<std::mutex> lock(unreadable_mutex);
    unreadable[path] = version;
  } catch (...) {
  }
}

}  // namespace

bool IsReadableHdf5(const std::string& path, const std::function<void(const Group& root)>& then) noexcept {
  FileVersion version;
  const bool known = VersionOf(path, &version);
  if (known && KnownUnreadable(path, version)) return false;
  if (!CheckerReadsWholeFile(path, CheckSecondsFor(path))) {
    // Only a file that did not change while it was checked: the verdict is that version's.
    FileVersion after;
    if (known && VersionOf(path, &after) && after == version) RememberUnreadable(path, version);
    return false;
  }
  if (!then) {
    return true;
  }
  try {
    SilenceErrorPrinting();
    Owned access(CreateAccessList(), H5Pclose);
    Owned file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.Get()), H5Fclose);
    Group group(file.Valid() ? H5Gopen2(file.Get(), "/", H5P_DEFAULT) : -1);
    if (group.m_id < 0) {
      return false;
    }
    then(group);
    return true;
  } catch (...) {
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
}

}  // namespace ss::h5
