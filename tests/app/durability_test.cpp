// What reaches the disk, in what order, as the system calls show it (strace): the run file is
// fsync'd before it is renamed into place, its folder after (so that the rename survives a
// power cut), and only then is the checkpoint, the last other copy of the run, removed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "run_conepen.hpp"
#include "tiny_inputs.hpp"

namespace conepen {
namespace {

namespace fs = std::filesystem;

TEST(Durability, RunFileIsOnTheDiskBeforeItsCheckpointIsRemoved) {
    if (std::system("strace -V > /dev/null 2>&1") != 0) GTEST_SKIP() << "no strace";
    const fs::path d = fs::temp_directory_path() / ("conepen_durable_" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d / "out");
    const std::string text = testing::scene_with_absolute_includes();
    std::ofstream(d / "scene.toml") << text;
    const fs::path log = d / "strace.log", out = d / "out" / "run.h5";
    const std::string cmd = "strace -f -y -e trace=fsync,rename,unlinkat,rmdir -o " + log.string() +
                            " " + CONEPEN_EXE + " --quiet simulate " + (d / "scene.toml").string() +
                            " -o " + out.string() + " > /dev/null 2>&1";
    const int st = std::system(cmd.c_str());
    if (st != 0 && !fs::exists(out)) GTEST_SKIP() << "strace cannot trace here (ptrace refused)";
    ASSERT_TRUE(fs::exists(out));
    std::vector<std::string> calls;
    std::ifstream lines(log);
    for (std::string line; std::getline(lines, line);) calls.push_back(line);
    const auto find = [&](const std::string& what, std::size_t from = 0) {
        for (std::size_t i = from; i < calls.size(); ++i)
            if (calls[i].find(what) != std::string::npos) return i;
        return calls.size();
    };
    const std::string folder = fs::canonical(d / "out").string();
    const std::size_t n = calls.size();
    const std::size_t synced = find("run.h5.partial>) = 0");
    const std::size_t renamed = find("run.h5.partial\", \"" + out.string() + "\") = 0");
    const std::size_t folder_synced = find("fsync(", renamed);
    const std::size_t removed = find("rmdir(\"" + out.string() + ".checkpoint\") = 0");
    ASSERT_LT(synced, n) << "the run file was never fsync'd";
    ASSERT_LT(renamed, n) << "no rename of the run file into place";
    ASSERT_LT(removed, n) << "the checkpoint folder was not removed";
    EXPECT_LT(synced, renamed);
    ASSERT_LT(folder_synced, n);
    EXPECT_NE(calls[folder_synced].find("<" + folder + ">) = 0"), std::string::npos)
        << calls[folder_synced];
    EXPECT_LT(folder_synced, removed);
    for (std::size_t i = 0; i < renamed; ++i)  // nothing of the checkpoint goes before that
        EXPECT_EQ(calls[i].find("unlinkat(") != std::string::npos &&
                      calls[i].find("run.h5.checkpoint>") != std::string::npos &&
                      calls[i].find("state.h5\"") != std::string::npos,
                  false)
            << calls[i];
    fs::remove_all(d);
}

}  // namespace
}  // namespace conepen
