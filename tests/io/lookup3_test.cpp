// lookup3 as HDF5 computes its metadata checksums: Bob Jenkins' own test vectors, and the
// superblock checksum of a file that HDF5 itself wrote to the disk (format 1.10).
#include "io/lookup3.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace conepen {
namespace {

TEST(Lookup3, MatchesTheReferenceVectors) {
    const char* text = "Four score and seven years ago";
    const auto* k = reinterpret_cast<const unsigned char*>(text);
    EXPECT_EQ(h5::lookup3(k, 0), 0xdeadbeefu);
    EXPECT_EQ(h5::lookup3(k, 30, 0), 0x17770551u);
    EXPECT_EQ(h5::lookup3(k, 30, 1), 0xcd628161u);
}

TEST(Lookup3, ReproducesTheSuperblockChecksumHdf5Wrote) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("conepen_lookup3_" + std::to_string(getpid()) + ".h5");
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_libver_bounds(fapl, H5F_LIBVER_V110, H5F_LIBVER_V110);
    H5Fclose(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl));
    H5Pclose(fapl);
    std::ifstream in(path, std::ios::binary);
    unsigned char sb[48] = {};
    in.read(reinterpret_cast<char*>(sb), sizeof sb);
    ASSERT_EQ(sb[8], 3);  // superblock version 3 (1.10 format)
    ASSERT_EQ(sb[9], 8);  // 8-byte offsets: the checksum follows 12 + 4 * 8 bytes
    std::uint32_t stored = 0;
    std::memcpy(&stored, sb + 44, 4);  // little-endian, as on every machine conepen runs on
    EXPECT_EQ(h5::lookup3(sb, 44), stored);
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace conepen
