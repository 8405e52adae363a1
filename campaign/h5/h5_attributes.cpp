// Attributes beyond h5file.cpp's scalars on groups. CopyAttributesFrom: HDF5 copies objects
// (H5Ocopy) but not attributes alone, so each is read with its own stored type and written back
// with it: a string stays variable- or fixed-length as it was, a number keeps its width.
#include <hdf5.h>

#include <algorithm>
#include <vector>

#include "campaign/h5/h5_detail.h"
#include "campaign/h5/h5file.h"

namespace ss::h5 {

using namespace detail;

void Group::CopyAttributesFrom(const Group& source) {
  for (const std::string& name : AttributeNames(source.m_id)) {
    Owned attr(H5Aopen(source.m_id, name.c_str(), H5P_DEFAULT), H5Aclose);
    Owned type(attr.Valid() ? H5Aget_type(attr.Get()) : -1, H5Tclose);
    Owned space(attr.Valid() ? H5Aget_space(attr.Get()) : -1, H5Sclose);
    if (!type.Valid() || !space.Valid()) {
      Fail("cannot open attribute", source.m_id, name);
    }
    const hssize_t count = H5Sget_simple_extent_npoints(space.Get());
    const std::size_t size = H5Tget_size(type.Get());
    if (count < 0 || size == 0) {
      Fail("cannot inspect attribute", source.m_id, name);
    }
    std::vector<unsigned char> buffer(std::max<std::size_t>(std::size_t(count) * size, 1));
    if (count > 0 && H5Aread(attr.Get(), type.Get(), buffer.data()) < 0) {
      Fail("cannot read attribute", source.m_id, name);
    }
    const bool variable = H5Tdetect_class(type.Get(), H5T_VLEN) > 0 || H5Tis_variable_str(type.Get()) > 0;
    if (H5Aexists(m_id, name.c_str()) > 0 && H5Adelete(m_id, name.c_str()) < 0) {
      Fail("cannot replace attribute", m_id, name);
    }
    Owned copy(H5Acreate2(m_id, name.c_str(), type.Get(), space.Get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    const bool written = copy.Valid() && (count == 0 || H5Awrite(copy.Get(), type.Get(), buffer.data()) >= 0);
    if (variable && count > 0) {
      H5Dvlen_reclaim(type.Get(), space.Get(), H5P_DEFAULT, buffer.data());
    }
    if (!written) {
      Fail("cannot copy attribute", m_id, name);
    }
  }
}

void Group::SetDatasetAttr(const std::string& dataset, const std::string& name, const std::string& value) {
  Owned object(H5Dopen2(m_id, dataset.c_str(), H5P_DEFAULT), H5Dclose);
  Owned type(H5Tcopy(H5T_C_S1), H5Tclose);
  Owned space(H5Screate(H5S_SCALAR), H5Sclose);
  if (!object.Valid() || !type.Valid() || !space.Valid() || H5Tset_size(type.Get(), H5T_VARIABLE) < 0 ||
      H5Tset_cset(type.Get(), H5T_CSET_UTF8) < 0) {
    Fail("cannot open dataset", m_id, dataset);
  }
  if (H5Aexists(object.Get(), name.c_str()) > 0 && H5Adelete(object.Get(), name.c_str()) < 0) {
    Fail("cannot replace attribute", object.Get(), name);
  }
  Owned attr(H5Acreate2(object.Get(), name.c_str(), type.Get(), space.Get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const char* text = value.c_str();
  if (!attr.Valid() || H5Awrite(attr.Get(), type.Get(), &text) < 0) {
    Fail("cannot write attribute", object.Get(), name);
  }
}

}  // namespace ss::h5
