// The charts of the stored pushes at the paper's own scale (study.json's paper_scale, a copy of
// data/reference/paper_scale/index.json): Fig. 3 (F_z against z_p with Eqs. 1 and 7), Fig. 4
// (D_MALT and D_TS against Theta, beside the study's own runs of the same material) and
// beta_meas against R/d per cone and definition of the zone, against beta_pred.
#pragma once

#include <nlohmann/json.hpp>

#include "chart_data.hpp"

namespace conepen::render {

// A push of the cone at its own size (cone_scale 1, or absent: before the key existed).
bool at_own_size(const nlohmann::json& run);

// Every push at its own size: F_z against z_p, with Eqs. 1 and 7 for its cone, grains and
// bed, as a study run's force chart draws them. Labelled by Theta and the push's name after
// its box ("awake_s1": awake grains, bed seed 1; "_axis..": a second position in the bed).
ForceDepthPlot paper_scale_force_depth(const nlohmann::json& ps);

// beta_meas against R/d of every push (cones at and below their own size): one series per
// cone and zone definition, with the 95 % intervals, against beta_pred. A fit that bounds no
// zone (beta_of_definition's zone false) is left out, and counted in its series' label.
IntervalPlot paper_scale_beta(const nlohmann::json& ps);

// Fig. 4 at the paper's scale: per material, D_MALT and D_TS at each Theta, the mean over
// the pushes at their own size with every grain awake (over all of them where none is), and
// the study's own runs of that material (`study_runs`, study.json's runs) as a second series.
DeviationPlot paper_scale_deviation(const nlohmann::json& ps, const nlohmann::json& study_runs);

}  // namespace conepen::render
