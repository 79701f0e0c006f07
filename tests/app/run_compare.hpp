// Two run files compared as a resumed run must equal an uninterrupted one: every dataset of
// /series, /frames and /bed, bit for bit (provenance, dates and wall times may differ).
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <vector>

#include "io/run_file.hpp"

namespace conepen {

template <class T>
inline bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Every dataset of /series, /frames and /bed, bit for bit.
inline void expect_identical_runs(const std::filesystem::path& a_path,
                                  const std::filesystem::path& b_path) {
    const RunReader a(a_path.string()), b(b_path.string());
    const Series sa = a.series(), sb = b.series();
    ASSERT_GT(sa.size(), 10u);
    EXPECT_TRUE(same_bits(sa.step, sb.step));
    EXPECT_TRUE(same_bits(sa.time, sb.time));
    EXPECT_TRUE(same_bits(sa.tip_z, sb.tip_z));
    EXPECT_TRUE(same_bits(sa.tip_depth, sb.tip_depth));
    EXPECT_TRUE(same_bits(sa.force_x, sb.force_x));
    EXPECT_TRUE(same_bits(sa.force_y, sb.force_y));
    EXPECT_TRUE(same_bits(sa.force_z, sb.force_z));
    EXPECT_TRUE(same_bits(sa.kinetic_energy, sb.kinetic_energy));
    EXPECT_TRUE(same_bits(sa.contact_count, sb.contact_count));
    EXPECT_TRUE(same_bits(sa.max_overlap, sb.max_overlap));
    EXPECT_EQ(sa.max_overlap.size(), sa.size());
    const auto fa = a.frame_names(), fb = b.frame_names();
    ASSERT_EQ(fa, fb);
    EXPECT_EQ(fa.size(), 3u);  // frames at z_p = 2 and 4 mm, and the end state
    for (const auto& name : fa) {
        const Frame x = a.read_frame(name), y = b.read_frame(name);
        EXPECT_EQ(x.step, y.step) << name;
        EXPECT_TRUE(same_bits(std::vector<double>{x.time, x.tip_z, x.tip_depth},
                              std::vector<double>{y.time, y.tip_z, y.tip_depth}))
            << name;
        EXPECT_TRUE(same_bits(x.id, y.id)) << name;
        EXPECT_TRUE(same_bits(x.radius, y.radius)) << name;
        EXPECT_TRUE(same_bits(x.position, y.position)) << name;
        EXPECT_TRUE(same_bits(x.velocity, y.velocity)) << name;
        EXPECT_TRUE(same_bits(x.angular_velocity, y.angular_velocity)) << name;
    }
    const ScalarTable ba = a.scalars("bed"), bb = b.scalars("bed");
    ASSERT_EQ(ba.size(), bb.size());
    for (const auto& [key, e] : ba) {
        ASSERT_TRUE(bb.count(key)) << key;
        EXPECT_EQ(std::memcmp(&e.value, &bb.at(key).value, sizeof(double)), 0) << key;
    }
}

}  // namespace conepen
