// `conepen render RUN.h5 [-o DIR]` and `conepen render STUDY_DIR [-o DIR]`: the off-screen
// renders of a run (render/), from the run file alone: section.png (Fig. 5 of Iikawa &
// Katsuragi: the slab through the cone axis coloured by v_z), axisymmetric.png (the (r, z)
// v_z grid of /analysis), bed_view.png (3D) and force_depth.json (the data of the F_z(z_p)
// chart with MALT and the modified model, render/chart_data.hpp, drawn by the report). Without -o
// the images go beside the run file; a study renders each run of STUDY_DIR/study.json into <run>/
// (under DIR when given), its study figures into figures/ (study_figures.hpp) and, rendered in
// place, lists them all in the `figures` of study.json. A folder of <run>/run.h5 without a
// study.json gets one first (study/study_json.hpp). Needs no display.
#include "render_runs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "bed_view_render.hpp"
#include "chart_data.hpp"
#include "core/error.hpp"
#include "core/file_lock.hpp"
#include "core/path_inside.hpp"
#include "core/units.hpp"
#include "run_views.hpp"
#include "section_layout.hpp"
#include "section_render.hpp"
#include "study/run_summary.hpp"
#include "study/study_json.hpp"
#include "study_figures.hpp"

namespace conepen::render {

namespace {

namespace fs = std::filesystem;

// The section's view: +-3R about the axis (no wider than the slab's grains, no narrower than
// 1.5 R), from 3R below the tip or the lowest grain up to the highest grain or the cone base,
// then the margins of the legend and the scale bar.
PlaneWindow section_view(const RunViews& v, int width, int height) {
    const PlacedCone& cone = v.overlays.cone;
    double lowest = std::numeric_limits<double>::infinity(), highest = -lowest, extent = 0.0;
    for (std::size_t i = 0; i < v.frame.radius.size(); ++i) {
        const double* p = &v.frame.position[3 * i];
        if (std::abs(p[1] - cone.axis_y) >= v.slab_half_width) continue;
        lowest = std::min(lowest, p[2] - v.frame.radius[i]);
        highest = std::max(highest, p[2] + v.frame.radius[i]);
        extent = std::max(extent, std::abs(p[0] - cone.axis_x) + v.frame.radius[i]);
    }
    if (!std::isfinite(lowest)) return {};  // no grain in the slab: render_section says so
    PlaneWindow view = render::default_section_view(cone, lowest, highest);
    const double half = std::clamp(extent, 1.5 * cone.shape.radius, view.x_max);  // [m]
    view.x_min = -half;
    view.x_max = half;
    return with_key_margins(view, width, height, legend_rows(v.overlays));
}

// Renders the three images and the chart data of one run into `out`; returns the failures (image:
// reason).
std::vector<std::string> render_run(const std::string& run_path, const fs::path& out,
                                    const study::RunOptions& g) {
    const RunViews v = load_run_views(run_path);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw RuntimeFailure(fmt::format("cannot create {}: {}", out.string(), ec.message()));
    std::vector<std::string> failures;
    const auto attempt = [&](const char* name, const std::function<double(const fs::path&)>& f) {
        const fs::path png = out / name;
        try {
            const double s = f(png);
            fmt::print("{}  ({:.1f} s)\n", png.string(), s);
        } catch (const std::exception& e) {
            failures.push_back(fmt::format("{}: {}", png.string(), e.what()));
        }
    };
    const PlacedCone& cone = v.overlays.cone;
    const std::string at = fmt::format("z_p = {:.1f} mm", 1e3 * v.tip_depth);

    attempt("section.png", [&](const fs::path& png) {
        render::SectionFigure fig;
        fig.title = fmt::format("{}: v_z in the slab |y - y_axis| < {:.1f} mm, {}", v.run_name,
                                1e3 * v.slab_half_width, at);
        fig.slab_half_width = v.slab_half_width;
        fig.scale_bar = scale_bar_length(cone.shape.radius);
        fig.view = section_view(v, fig.width, fig.height);
        return render::render_section(v.frame, v.overlays, fig, png).image.seconds;
    });
    if (v.axisymmetric) {
        attempt("axisymmetric.png", [&](const fs::path& png) {
            const render::AxisymmetricField& f = *v.axisymmetric;
            render::AxisymmetricFigure fig;
            fig.title = fmt::format("{}: v_z averaged over azimuth and {} frame(s), {}", v.run_name,
                                    v.analysis->frames, at);
            fig.scale_bar = scale_bar_length(cone.shape.radius);
            const double r_max = f.r0 + f.nr * f.dr;  // [m]
            fig.view = with_key_margins({-r_max, r_max, f.z0, f.z0 + f.nz * f.dz}, fig.width,
                                        fig.height, legend_rows(v.overlays));
            return render::render_axisymmetric_map(f, v.overlays, fig, png).image.seconds;
        });
    } else if (!g.quiet) {
        fmt::print("{}  skipped: {}\n", (out / "axisymmetric.png").string(),
                   v.analysis ? "the analysed (r, z) grid has no values"
                              : "no /analysis in the run file (run `conepen analyze` first)");
    }
    attempt("bed_view.png", [&](const fs::path& png) {
        render::BedViewFigure fig;
        fig.title = fmt::format("{}: grain speed, front half cut away, {}", v.run_name, at);
        return render::render_bed_view(v.frame, cone, fig, png).image.seconds;
    });
    attempt("force_depth.json", [&](const fs::path& file) {
        render::ForceDepthPlot plot = v.force_depth;
        const std::string material =
            v.material_name.empty() ? "" : fmt::format(", Type {}", v.material_name);
        plot.title = v.phi_paper ? fmt::format("{}{}", v.run_name, material)
                                 : fmt::format("{}{} (no phi in the run: models not drawn)",
                                               v.run_name, material);
        const auto start = std::chrono::steady_clock::now();
        render::write_chart_json(render::force_depth_json(plot), file);
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
    return failures;
}

}  // namespace

int render(const RenderArgs& a, const study::RunOptions& g) {
    const fs::path input(a.input);
    if (!fs::exists(input))
        throw InputError({a.input, 0, ""}, "", "no such run file or study folder");
    if (!fs::is_directory(input)) {
        const fs::path out = a.out_dir.empty() ? input.parent_path() : fs::path(a.out_dir);
        const auto failures = render_run(a.input, out.empty() ? fs::path(".") : out, g);
        if (failures.empty()) return 0;
        std::string all;
        for (const auto& f : failures) all += (all.empty() ? "" : "; ") + f;
        throw RuntimeFailure("render failed: " + all);
    }
    // A study folder: its index (built from the runs when it has no study.json), each run's
    // images into <run>/, the study's figures into figures/, then the index's figures object.
    const fs::path out_root = a.out_dir.empty() ? input : fs::path(a.out_dir);
    std::error_code ec;
    const bool in_place = a.out_dir.empty() || fs::equivalent(out_root, input, ec);
    // The study folder is written (images, study.json): one writer at a time.
    const FileLock lock(study_lock_path(a.input), "study folder " + a.input, g.quiet);
    nlohmann::json index = study::load_or_build_study_index(a.input, in_place);
    int status = 0;
    for (const nlohmann::json& entry : index.value("runs", nlohmann::json::array())) {
        const std::string name = entry.value("run", "");
        try {
            // Only run files inside the study folder, images only beside them (or under -o).
            const fs::path run = path_inside(input, entry.value("path", name + "/run.h5"),
                                             (input / "study.json").string(), "runs[].path");
            const fs::path out = out_root / run.parent_path().lexically_relative(input);
            for (const auto& f : render_run(run.string(), out, g)) {
                std::fprintf(stderr, "conepen: failed: render: %s\n", f.c_str());
                status = 1;
            }
        } catch (const InputError& e) {
            std::fprintf(stderr, "conepen: error: %s\n", e.what());
            if (status == 0) status = 2;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "conepen: failed: %s: %s\n", name.c_str(), e.what());
            status = 1;
        }
    }
    for (const auto& f : render_study_figures(index, a.input, out_root.string(), g.quiet)) {
        std::fprintf(stderr, "conepen: failed: render: %s\n", f.c_str());
        status = 1;
    }
    if (in_place) {
        study::attach_figures_on_disk(a.input, index);
        study::write_json_file((input / "study.json").string(), index);
        if (!g.quiet) fmt::print("{}  (figures listed)\n", (input / "study.json").string());
    }
    return status;
}

}  // namespace conepen::render
