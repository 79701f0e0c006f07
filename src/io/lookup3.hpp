// Bob Jenkins' lookup3 hash (hashlittle, 2006, public domain), the checksum of HDF5's
// metadata (H5_checksum_lookup3 in HDF5's H5checksum.c, with initval 0): written here because
// HDF5 does not export it, and conepen must repair one checksum that HDF5 1.10's
// H5Fget_file_image leaves stale (the superblock's, after clearing its status flags in the
// image; see MemoryFile::commit_to in io/h5.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

namespace conepen::h5 {

std::uint32_t lookup3(const unsigned char* key, std::size_t length, std::uint32_t initval = 0);

}  // namespace conepen::h5
