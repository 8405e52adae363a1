// What h5file.cpp and h5_readable.cpp share: an owning identifier, errors as exceptions, link
// and attribute names. Internal to campaign/h5/: it includes hdf5.h.
#pragma once

#include <hdf5.h>

#include <string>
#include <utility>
#include <vector>

namespace ss::h5::detail {

// Owns one identifier and closes it with the matching H5?close.
class Owned {
 public:
  Owned(hid_t id, herr_t (*close)(hid_t)) : m_id(id), m_close(close) {}
  Owned(Owned&& other) noexcept : m_id(std::exchange(other.m_id, -1)), m_close(other.m_close) {}
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  ~Owned() {
    if (m_id >= 0) {
      m_close(m_id);
    }
  }
  hid_t Get() const { return m_id; }
  bool Valid() const { return m_id >= 0; }

 private:
  hid_t m_id;
  herr_t (*m_close)(hid_t);
};

// HDF5 prints its whole error stack to stderr by default; we report errors as exceptions instead.
void SilenceErrorPrinting();

// Throws "h5: <what> (HDF5's innermost reason)".
[[noreturn]] void Fail(const std::string& what);
// Fail("cannot open group", loc, "abc") throws "h5: cannot open group 'abc' in /runs (reason)".
[[noreturn]] void Fail(const std::string& what, hid_t loc, const std::string& name = "");

std::string PathOf(hid_t id);

// A file access list with a strong close: closing the file closes every object in it.
hid_t CreateAccessList();

// The whole-file check itself (h5_readable.cpp): every group, attribute and dataset read back.
// Never throws. HDF5 may crash inside it on a damaged file: call it in the checker process.
bool ReadsWholeFile(const std::string& path) noexcept;

// Sorted names of a group's links and of an object's attributes.
std::vector<std::string> LinkNames(hid_t group);
std::vector<std::string> AttributeNames(hid_t obj);

}  // namespace ss::h5::detail
