// Group::ContentDigest: FNV-1a 64 over everything below a group, for the content_digest of a run
// file's run and of an archive's /campaign group.
//
// Everything that makes a group what it is goes in, in sorted order: each member's name and
// kind, each attribute's and dataset's type class, size and shape, and its values as read back
// (the text of variable-length strings, not where HDF5 keeps them). So a value changed, a type
// changed, a member removed or renamed all change the digest, while the same content written
// twice (compressed or not, in a run file or copied into the archive) gives the same one.
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "campaign/h5/h5_detail.h"
#include "campaign/h5/h5file.h"
#include "campaign/spec/fnv1a64.h"

namespace ss::h5 {

using namespace detail;

namespace {

const int kMaxDigestDepth = 64;  // as the whole-file check: deeper is damage (or a link loop)

class ContentHash {
 public:
  void Add(const void* data, std::size_t size) { m_hash.AddBytes(data, size); }
  void Add(const std::string& text) {
    Add(std::uint64_t(text.size()));
    Add(text.data(), text.size());
  }
  void Add(std::uint64_t value) { Add(&value, sizeof value); }
  std::string Hex() const { return m_hash.Hex(); }

 private:
  Fnv1a64 m_hash;
};

// The type and the values of one attribute or dataset, read through `read(memType, buffer)`.
template <typename Read>
void AddValues(ContentHash& h, hid_t fileType, hid_t space, const Read& read) {
  const int rank = H5Sget_simple_extent_ndims(space);
  const hssize_t count = H5Sget_simple_extent_npoints(space);
  if (rank < 0 || count < 0) {
    Fail("cannot inspect a dataspace");
  }
  std::vector<hsize_t> dims(std::size_t(rank), 0);
  if (rank > 0) {
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  }
  h.Add(std::uint64_t(H5Tget_class(fileType)));
  h.Add(std::uint64_t(rank));
  for (hsize_t d : dims) {
    h.Add(std::uint64_t(d));
  }
  if (count == 0) {
    return;
  }
  if (H5Tis_variable_str(fileType) > 0) {
    Owned memType(H5Tcopy(fileType), H5Tclose);  // its character set too (UTF-8 or ASCII)
    std::vector<char*> texts(std::size_t(count), nullptr);
    if (read(memType.Get(), texts.data()) < 0) {
      Fail("cannot read strings");
    }
    for (const char* text : texts) {
      h.Add(std::string(text != nullptr ? text : ""));
    }
    Owned memSpace(H5Screate_simple(1, std::vector<hsize_t>{hsize_t(count)}.data(), nullptr), H5Sclose);
    H5Dvlen_reclaim(memType.Get(), memSpace.Get(), H5P_DEFAULT, texts.data());
    return;
  }
  if (H5Tdetect_class(fileType, H5T_VLEN) > 0) {
    throw std::runtime_error("h5: a variable-length type the digest does not read");
  }
  Owned memType(H5Tget_native_type(fileType, H5T_DIR_ASCEND), H5Tclose);
  const std::size_t size = memType.Valid() ? H5Tget_size(memType.Get()) : 0;
  if (size == 0) {
    Fail("cannot map a stored type to memory");
  }
  h.Add(std::uint64_t(size));
  std::vector<unsigned char> buffer(std::size_t(count) * size);
  if (read(memType.Get(), buffer.data()) < 0) {
    Fail("cannot read values");
  }
  h.Add(buffer.data(), buffer.size());
}

void AddAttributes(ContentHash& h, hid_t obj, const std::string& except) {
  for (const std::string& name : AttributeNames(obj)) {
    if (name == except) {
      continue;
    }
    Owned attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
    Owned type(H5Aget_type(attr.Get()), H5Tclose);
    Owned space(H5Aget_space(attr.Get()), H5Sclose);
    if (!attr.Valid() || !type.Valid() || !space.Valid()) {
      Fail("cannot open attribute", obj, name);
    }
    h.Add("@" + name);
    AddValues(h, type.Get(), space.Get(),
              [&](hid_t memType, void* buffer) { return H5Aread(attr.Get(), memType, buffer); });
  }
}

void AddGroup(ContentHash& h, hid_t group, const std::string& except, int depth) {
  if (depth > kMaxDigestDepth) {
    throw std::runtime_error("h5: groups nested too deep at " + PathOf(group));
  }
  AddAttributes(h, group, except);
  for (const std::string& name : LinkNames(group)) {
    Owned object(H5Oopen(group, name.c_str(), H5P_DEFAULT), H5Oclose);
    if (!object.Valid()) {
      Fail("cannot open", group, name);
    }
    const H5I_type_t kind = H5Iget_type(object.Get());
    h.Add("/" + name);
    h.Add(std::uint64_t(kind));
    if (kind == H5I_GROUP) {
      AddGroup(h, object.Get(), "", depth + 1);
    } else if (kind == H5I_DATASET) {
      AddAttributes(h, object.Get(), "");
      Owned type(H5Dget_type(object.Get()), H5Tclose);
      Owned space(H5Dget_space(object.Get()), H5Sclose);
      if (!type.Valid() || !space.Valid()) {
        Fail("cannot inspect dataset", group, name);
      }
      AddValues(h, type.Get(), space.Get(), [&](hid_t memType, void* buffer) {
        return H5Dread(object.Get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
      });
    }
  }
}

}  // namespace

std::string Group::ContentDigest(const std::string& except_attribute) const {
  ContentHash h;
  AddGroup(h, m_id, except_attribute, 0);
  return h.Hex();
}

}  // namespace ss::h5
