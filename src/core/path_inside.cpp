#include "core/path_inside.hpp"

#include "core/error.hpp"

namespace conepen {

namespace fs = std::filesystem;

fs::path path_inside(const fs::path& root, const std::string& relative,
                     const std::string& index_file, const std::string& key) {
    const fs::path rel(relative);
    const auto refuse = [&](const std::string& why) {
        throw InputError({index_file, 0, key}, relative, why,
                         "a path relative to the study folder, inside it");
    };
    if (relative.empty()) refuse("empty path");
    if (rel.is_absolute()) refuse("absolute path: it would leave the study folder");
    for (const auto& part : rel.lexically_normal())
        if (part == "..") refuse("the path leaves the study folder");
    // Symbolic links on the way may still point out: compare the resolved paths.
    std::error_code ec;
    const fs::path base = fs::weakly_canonical(root, ec);
    const fs::path full = fs::weakly_canonical(root / rel, ec);
    if (ec) refuse("cannot resolve the path: " + ec.message());
    const auto [end, _] = std::mismatch(base.begin(), base.end(), full.begin(), full.end());
    if (end != base.end()) refuse("the path leads out of the study folder (a symbolic link)");
    return root / rel;
}

}  // namespace conepen
