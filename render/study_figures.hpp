// The study-level chart data of `conepen render STUDY_DIR`, from DIR/study.json and the run
// files it lists, into OUT/figures/ (OUT = DIR unless -o names another folder), as the JSON
// documents of chart_data.hpp that the report draws:
//   force_depth_<material>.json  Fig. 3 of Iikawa & Katsuragi: F_z(z_p) of the material's
//                                cones with MALT (Eq. 1) and the modified model (Eq. 7)
//   deviation.json               Fig. 4: D_MALT and D_TS against Theta, per material
//   sandpiles.json               Fig. 2: the sandpile profiles and their fitted flanks (when
//                                the study has sandpiles)
//   speed_error.json             wall time against the error of D_MALT (when the study has a
//                                speed_error comparison); a setting's repeats on other beds
//                                (<setting>_seed<k>) carry no label
//   paper_scale.json             Fig. 3 of the stored pushes at the paper's scale (when the
//                                study has paper_scale), paper_scale_deviation.json their
//                                Fig. 4 beside the study's runs, paper_scale_beta.json their
//                                beta_meas against R/d (paper_scale_charts.hpp), and
//                                paper_scale/<push>.png their Fig. 5 maps (paper_scale_maps.hpp)
//   piles.json                   phi against the pile's size per material (when the study
//                                has piles; pile_convergence.hpp)
// A chart without data (no run of a material with a force curve, no D values) is skipped
// with a line that says why, not an error.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace conepen::render {

// Prints each written file with its time; returns the failures ("FILE: reason").
std::vector<std::string> render_study_figures(const nlohmann::json& index,
                                              const std::string& study_dir,
                                              const std::string& out_dir, bool quiet);

}  // namespace conepen::render
