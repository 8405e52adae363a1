// What a file stores, by kind and type, for checks of it against campaign/format/layout.json.
#include <hdf5.h>

#include "campaign/h5/h5_detail.h"
#include "campaign/h5/h5file.h"

namespace ss::h5 {

using namespace detail;

namespace {

std::string TypeName(hid_t type) {
  const H5T_class_t kind = H5Tget_class(type);
  const std::size_t bytes = H5Tget_size(type);
  if (kind == H5T_STRING) {
    return "string";
  }
  if (kind == H5T_FLOAT && (bytes == 8 || bytes == 4)) {
    return bytes == 8 ? "float64" : "float32";
  }
  if (kind == H5T_INTEGER && H5Tget_sign(type) == H5T_SGN_2 && (bytes == 8 || bytes == 4)) {
    return bytes == 8 ? "int64" : "int32";
  }
  return "other";
}

}  // namespace

bool Group::IsGroup(const std::string& name) const {
  Owned object(H5Oopen(m_id, name.c_str(), H5P_DEFAULT), H5Oclose);
  if (!object.Valid()) {
    Fail("cannot open", m_id, name);
  }
  return H5Iget_type(object.Get()) == H5I_GROUP;
}

std::string Group::AttrType(const std::string& name) const {
  Owned attr(H5Aopen(m_id, name.c_str(), H5P_DEFAULT), H5Aclose);
  Owned type(attr.Valid() ? H5Aget_type(attr.Get()) : -1, H5Tclose);
  if (!type.Valid()) {
    Fail("cannot inspect attribute", m_id, name);
  }
  return TypeName(type.Get());
}

std::string Group::DatasetType(const std::string& name) const {
  Owned dataset(H5Dopen2(m_id, name.c_str(), H5P_DEFAULT), H5Dclose);
  Owned type(dataset.Valid() ? H5Dget_type(dataset.Get()) : -1, H5Tclose);
  if (!type.Valid()) {
    Fail("cannot inspect dataset", m_id, name);
  }
  return TypeName(type.Get());
}

}  // namespace ss::h5
