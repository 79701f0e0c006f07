// Helpers of the scene-file tests: load a scene text as if it were data/scenes/test.toml (so
// `from` paths resolve), edit one line of it, and read the InputError it must throw.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "core/error.hpp"
#include "core/scene.hpp"

namespace conepen::testing {

inline const std::string kScenes = std::string(CONEPEN_SOURCE_DIR) + "/data/scenes/";

inline Scene load(const std::string& text) {
    return load_scene_string(text, kScenes + "test.toml");
}

// `s` with its first `from` replaced by `to` (a test failure when `from` is absent).
inline std::string replace(std::string s, const std::string& from, const std::string& to) {
    const auto k = s.find(from);
    EXPECT_NE(k, std::string::npos) << from;
    return s.replace(k, from.size(), to);
}

// The message of the InputError that loading `text` must throw.
inline std::string error_of(const std::string& text) {
    try {
        load(text);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return {};
}

inline void expect_contains(const std::string& msg, std::initializer_list<std::string> parts) {
    for (const auto& p : parts)
        EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
}

}  // namespace conepen::testing
