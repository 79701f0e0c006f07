// A file that lies is caught: a bit flipped anywhere in a run file either makes `info` and
// `analyze` report corruption (exit 1 or 2, naming what could not be read) or changes nothing
// they print. Checked on one flip in the cone force, where a silent flip did change the final
// F_z before, and on 72 flips at random places, each read by both commands (144 runs).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <regex>
#include <string>

#include "run_conepen.hpp"
#include "tiny_inputs.hpp"

namespace conepen {
namespace {

namespace fs = std::filesystem;
using testing::run;

struct Trial {
    fs::path dir, pristine, scene;
};

std::string read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}
void write_bytes(const fs::path& p, const std::string& b) {
    std::ofstream(p, std::ios::binary | std::ios::trunc) << b;
}

// The tiny CLI scene simulated and analysed once: the pristine run file.
Trial make_trial(const std::string& tag) {
    Trial t;
    t.dir = fs::temp_directory_path() / ("conepen_flip_" + tag + "_" + std::to_string(getpid()));
    fs::remove_all(t.dir);
    fs::create_directories(t.dir / "copy");
    const std::string text = testing::scene_with_absolute_includes();
    t.scene = t.dir / "scene.toml";
    std::ofstream(t.scene) << text;
    t.pristine = t.dir / "pristine" / "run.h5";
    EXPECT_EQ(run("--quiet simulate " + t.scene.string() + " -o " + t.pristine.string()).status, 0);
    EXPECT_EQ(run("--quiet analyze " + t.pristine.string()).status, 0);
    return t;
}

// What a command prints, without its timing (which differs from run to run).
std::string stable(const std::string& output) {
    return std::regex_replace(output, std::regex("analysis +[0-9.]+ s;"), "analysis ...");
}

// Output of `cmd` on `bytes` as copy/run.h5 (summary.json reset beside it).
testing::Result run_on(const Trial& t, const std::string& bytes, const std::string& cmd) {
    const fs::path copy = t.dir / "copy" / "run.h5";
    write_bytes(copy, bytes);
    fs::copy_file(t.pristine.parent_path() / "summary.json", t.dir / "copy" / "summary.json",
                  fs::copy_options::overwrite_existing);
    testing::Result r = run(cmd + " " + copy.string());
    r.output = stable(r.output);
    return r;
}

// Offset in the file of the first chunk of `dataset` (HDF5 1.10.5+).
std::uint64_t chunk_offset(const fs::path& file, const std::string& dataset) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
    hsize_t offset[2];
    unsigned mask = 0;
    haddr_t addr = 0;
    hsize_t size = 0;
    const hid_t space = H5Dget_space(d);
    EXPECT_GE(H5Dget_chunk_info(d, space, 0, offset, &mask, &addr, &size), 0);
    EXPECT_GT(size, 0u);
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
    return addr + size / 2;
}

TEST(BitFlip, FlippedBitInTheConeForceIsReportedAsCorruptionNamingTheDataset) {
    const Trial t = make_trial("force");
    std::string bytes = read_bytes(t.pristine);
    bytes[chunk_offset(t.pristine, "/series/force_z")] ^= 0x10;
    for (const char* cmd : {"info", "analyze"}) {
        const auto r = run_on(t, bytes, cmd);
        EXPECT_EQ(r.status, 2) << cmd << ": " << r.output;
        EXPECT_NE(r.output.find("corrupted"), std::string::npos) << cmd << ": " << r.output;
        if (std::string(cmd) == "info") {
            EXPECT_NE(r.output.find("/series/force_z"), std::string::npos) << r.output;
        }
    }
    fs::remove_all(t.dir);
}

TEST(BitFlip, EveryRandomFlipIsReportedOrChangesNothingPrinted) {
    const Trial t = make_trial("random");
    const std::string pristine = read_bytes(t.pristine);
    const auto info0 = run_on(t, pristine, "info");
    const auto analyze0 = run_on(t, pristine, "analyze");
    ASSERT_EQ(info0.status, 0) << info0.output;
    ASSERT_EQ(analyze0.status, 0) << analyze0.output;
    std::mt19937_64 rng(20261223);
    std::uniform_int_distribution<std::size_t> where(0, pristine.size() - 1);
    std::uniform_int_distribution<int> bit(0, 7);
    int reported = 0, harmless = 0;
    for (int k = 0; k < 72; ++k) {
        const std::size_t at = where(rng);
        std::string bytes = pristine;
        bytes[at] = static_cast<char>(bytes[at] ^ (1 << bit(rng)));
        for (const auto* ref : {&info0, &analyze0}) {
            const auto r = run_on(t, bytes, ref == &info0 ? "info" : "analyze");
            SCOPED_TRACE("byte " + std::to_string(at) + ": " + r.output);
            if (r.status == 0) {
                EXPECT_EQ(r.output, ref->output);  // exit 0 only when nothing changed
                ++harmless;
            } else {
                EXPECT_TRUE(r.status == 1 || r.status == 2);  // never a crash
                EXPECT_NE(r.output.find("conepen: "), std::string::npos);
                ++reported;
            }
        }
    }
    std::printf(
        "144 runs on flipped files: %d reported the corruption, %d printed what the "
        "intact file gives (the flip hit no byte they read)\n",
        reported, harmless);
    fs::remove_all(t.dir);
}

}  // namespace
}  // namespace conepen
