// analyze_run on a run file written with RunWriter: scalars are read from /scene and /bed, and
// the window holds the frames within the tip travel of the last one.
#include "analysis/analyze_run.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "analysis/synthetic_bed.hpp"
#include "core/error.hpp"

namespace conepen::analysis {
namespace {

namespace fs = std::filesystem;

struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::temp_directory_path() / ("conepen_analyze_run_" + std::to_string(::getpid()));
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
};

TEST(AnalyzeRun, WindowOfTheLastFramesGivesTheSz) {
    testing::BedSpec spec;
    spec.lx = spec.ly = 0.1;
    spec.height = 0.08;
    const testing::Bed bed = testing::make_bed(spec);
    TempDir dir;
    const std::string path = (dir.path / "run.h5").string();
    {
        RunWriter w(path);
        w.write_scene("", "",
                      {{"intruder/half_angle", {spec.theta, "rad"}},
                       {"intruder/radius", {spec.radius, "m"}},
                       {"intruder/speed", {-spec.velocity_z, "m/s"}},
                       {"bed/width", {bed.box.lx, "m"}},
                       {"bed/depth", {bed.box.ly, "m"}},
                       {"material/repose_angle_paper", {deg_to_rad(25.0), "rad"}}});
        w.write_group_scalars("bed", {{"axis_x", {bed.cone.axis_x, "m"}},
                                      {"axis_y", {bed.cone.axis_y, "m"}},
                                      {"surface_z", {bed.surface_z, "m"}},
                                      {"mean_diameter", {spec.d, "m"}}});
        // Tip 20 mm higher (outside the 3 mm window), then three frames 1 mm apart whose SZ
        // grains (those moving at the cone's speed) ride with the tip while the rest stay,
        // ending at the synthetic bed.
        for (double up : {0.02, 0.002, 0.001, 0.0}) {
            Frame f = bed.frame;
            f.tip_z += up;
            f.time = 0.1 - up / -spec.velocity_z;
            for (std::size_t k = 0; k < f.size(); ++k)
                if (f.velocity[3 * k + 2] < 0.5 * spec.velocity_z) f.position[3 * k + 2] += up;
            w.write_frame(f);
        }
        w.finish();
    }
    const RunReader run(path);
    const AnalysisResult r = analyze_run(run, AnalysisOptions{});
    EXPECT_EQ(r.frames, 3);
    EXPECT_NEAR(r.tip_travel, 0.002, 1e-12);
    ASSERT_TRUE(r.sz.found);
    ASSERT_EQ(r.sz.beta.status, BetaFitStatus::ok);
    EXPECT_NEAR(rad_to_deg(r.sz.beta.beta), 30.0, 1.0);  // as for the frame alone
    ASSERT_TRUE(r.paper_phi.beta_pred);
    EXPECT_NEAR(rad_to_deg(*r.paper_phi.beta_pred), 32.5, 1e-12);
    EXPECT_EQ(r.axisymmetric.frames, 3);

    const AnalysisResult first = analyze_run(run, AnalysisOptions{}, run.frame_names().front());
    EXPECT_EQ(first.frames, 1);
    EXPECT_THROW(analyze_run(run, AnalysisOptions{}, "no-such-frame"), InputError);
}

TEST(AnalyzeRun, MissingScalarIsAnInputError) {
    TempDir dir;
    const std::string path = (dir.path / "bare.h5").string();
    {
        RunWriter w(path);
        w.write_scene("", "", {{"intruder/half_angle", {1.0, "rad"}}});
        w.finish();
    }
    const RunReader run(path);
    try {
        analyze_run(run, AnalysisOptions{});
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/bed/axis_x"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace conepen::analysis
