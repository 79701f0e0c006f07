// A word as a POSIX shell reads it back unchanged: left bare when it holds only characters
// that no shell treats specially, else in single quotes (a quote inside as '\'').
#pragma once

#include <string>

namespace conepen {

inline std::string shell_quote(const std::string& word) {
    const bool bare = !word.empty() && word.find_first_not_of(
                                           "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                           "0123456789_./:=@%+,-") == std::string::npos;
    if (bare) return word;
    std::string out = "'";
    for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

}  // namespace conepen
