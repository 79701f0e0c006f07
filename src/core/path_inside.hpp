// Paths that a study index names, kept inside the study folder: a `path` of study.json is
// relative to the folder and may not leave it (no absolute path, no "..", no symbolic link
// that points out), so that `render` and `report` read and write only inside the folder they
// are given, whatever the index says.
#pragma once

#include <filesystem>
#include <string>

namespace conepen {

// root / relative when that stays inside root (resolved through existing symbolic links);
// throws InputError naming `index_file`, `key` and the path otherwise.
std::filesystem::path path_inside(const std::filesystem::path& root, const std::string& relative,
                                  const std::string& index_file, const std::string& key);

}  // namespace conepen
