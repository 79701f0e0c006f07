// Fig. 5 at the paper's scale, drawn from a stored push (data/reference/paper_scale/): the
// 75 deg cone's awake push at burial. Its zone rides with the cone (v_z = -50 mm/s, the blue
// end of the map) and the bed far out is at rest (white), mirrored about the axis.
#include "paper_scale_maps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/data_path.hpp"
#include "core/error.hpp"
#include "png_file.hpp"
#include "render/synthetic_bed.hpp"
#include "render/test_dir.hpp"

namespace conepen::render {
namespace {

using nlohmann::json;

constexpr const char* kPush = "B_cone75_300x80mm_awake_s1";

// The push's entry of data/reference/paper_scale/index.json, as study.json copies it.
json stored_entry() {
    std::ifstream in(data_path("reference/paper_scale/index.json"));
    const json index = json::parse(in);
    for (const json& r : index.at("runs"))
        if (r.at("name") == kPush) return r;
    ADD_FAILURE() << kPush << " is not in the index";
    return json();
}

TEST(PaperScaleMaps, StoredPushShowsItsZoneRidingAndTheBedAtRest) {
    const json run = stored_entry();
    ASSERT_TRUE(run.is_object());
    const auto dir = make_test_dir("paper_scale_maps");
    const AxisymmetricImage out = render_paper_scale_map(run, dir / "map.png");
    std::printf("paper-scale map: %.2f s -> %s\n", out.image.seconds, out.image.path.c_str());
    const RgbImage image = read_png(dir / "map.png");
    ASSERT_EQ(image.width, 1600);
    ASSERT_EQ(image.height, 1200);
    EXPECT_FALSE(is_uniform(image));
    // The map's frame: r across (mirrored), z' up from the tip. The grains under the cone's
    // face ride with it (z' = -3 to -6 mm, 10 and 16 mm off the axis, both sides: v_z = -30 to
    // -46 mm/s in the stored map, the blue end of its +-44 mm/s; the axis itself carries the
    // lines of the tip and the zones); the bed 70 mm out and 30 to 60 mm below the tip is at
    // rest (|v_z| < 1 mm/s): nearly white. A sample or two may fall on a drawn line.
    const PlaneMapping& m = out.mapping;
    int blue = 0, light = 0, samples = 0;
    for (double z : {-0.003, -0.005, -0.006})
        for (double x : {-0.016, -0.010, 0.010, 0.016}) {
            blue += is_blue(image.at(static_cast<int>(m.column(x)), static_cast<int>(m.row(z))));
            ++samples;
        }
    for (double z = -0.060; z <= -0.030; z += 0.005)
        for (double x : {-0.070, 0.070}) {
            const auto p = image.at(static_cast<int>(m.column(x)), static_cast<int>(m.row(z)));
            light += p[0] > 200 && p[1] > 200 && p[2] > 200;
        }
    std::printf("blue samples in the zone: %d of %d; light samples far out: %d of 14\n", blue,
                samples, light);
    EXPECT_GE(blue, samples - 2);
    EXPECT_GE(light, 12);
}

TEST(PaperScaleMaps, FolderOutsideTheStoredRunsOrMissingFilesAreInputErrors) {
    json run = stored_entry();
    ASSERT_TRUE(run.is_object());
    const auto dir = make_test_dir("paper_scale_maps_bad");
    for (const char* folder : {"data/reference/paper_scale/../sz", "/etc", "data/reference/sz"}) {
        run["folder"] = folder;
        try {
            render_paper_scale_map(run, dir / "bad.png");
            ADD_FAILURE() << folder << " was accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.where().key, "paper_scale.runs[].folder") << folder;
        }
    }
    run["folder"] = "data/reference/paper_scale/no_such_push";
    EXPECT_THROW(render_paper_scale_map(run, dir / "bad.png"), InputError);
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.png"));
}

}  // namespace
}  // namespace conepen::render
