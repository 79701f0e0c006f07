// A small disk for the disk-full tests: a tmpfs of `kib` KiB mounted at a fresh folder (as
// root), which fill_to() fills until only so much is free. Where mounting is impossible (not
// root, no mount namespace), mounted() is false and the tests fall back to a file-size limit
// (`ulimit -f`), under which every write past the limit fails with EFBIG: the same failure
// path through conepen's checked writes, with "File too large" as its cause.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace conepen::testing {

class SmallDisk {
  public:
    SmallDisk(const std::string& name, int kib) {
        dir_ = std::filesystem::temp_directory_path() /
               ("conepen_disk_" + name + "_" + std::to_string(getpid()));
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
        const std::string cmd = "mount -t tmpfs -o size=" + std::to_string(kib) + "k tmpfs " +
                                dir_.string() + " 2>/dev/null";
        mounted_ = geteuid() == 0 && std::system(cmd.c_str()) == 0;
    }
    ~SmallDisk() {
        if (mounted_) std::system(("umount " + dir_.string()).c_str());
        std::filesystem::remove_all(dir_);
    }
    SmallDisk(const SmallDisk&) = delete;
    SmallDisk& operator=(const SmallDisk&) = delete;

    bool mounted() const { return mounted_; }
    const std::filesystem::path& dir() const { return dir_; }

    // Writes the filler file until at most `free_kib` KiB are free (tmpfs only).
    void fill_to(int free_kib) {
        free_space();
        std::ofstream out(dir_ / "filler", std::ios::binary);
        const std::vector<char> block(1024, 0);
        while (available_kib() > free_kib && out.write(block.data(), block.size())) out.flush();
    }
    void free_space() { std::filesystem::remove(dir_ / "filler"); }

    long available_kib() const {
        return static_cast<long>(std::filesystem::space(dir_).available / 1024);
    }

  private:
    std::filesystem::path dir_;
    bool mounted_ = false;
};

}  // namespace conepen::testing
