// phi against the pile's size N (data/reference/piles/results.json, written by
// data/reference/make_piles.py): per material the mean angle of repose of the pours at each N
// with its 95 % interval (1.96 standard errors over the seeds, or the flank fit's own for one
// pour), the pours with sleeping grains, those with every grain awake and those of grains E / F
// softer (one series per divisor F) as series, the fits phi(N) = phi_inf - a N^(-1/3) to the
// awake pours and to each divisor's softened pours as curves, and the paper's phi (Iikawa &
// Katsuragi, Table 1: 17.3 / 25.0 / 35.6 / 38.6 deg for Types A-D) as a line in the material's
// colour.
#pragma once

#include <nlohmann/json.hpp>

#include "chart_data.hpp"

namespace conepen::render {

// `piles`: study.json's copy of piles/results.json ({"materials": {name: {"paper_phi_deg",
// "sizes": {N: {"sleep"|"awake": {"phi_mean_deg", "phi_se_deg", "pours"}, "softened": {F:
// {...}}}}, "convergence": {"phi_inf_deg", "phi_inf_se_deg", "a_deg", "sizes"} | null,
// "convergence_softened": {F: {...} | null}}}}). Sizes that are not
// positive integers and means that are not numbers are left out; an empty plot where no
// material has a pile.
IntervalPlot pile_convergence_plot(const nlohmann::json& piles);

// phi(N) = phi_inf - a N^(-1/3) [deg] of a "convergence" entry at N grains.
double converged_phi_at(const nlohmann::json& convergence, double n);

}  // namespace conepen::render
