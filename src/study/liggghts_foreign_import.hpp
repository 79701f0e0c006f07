// Import of a LIGGGHTS run that conepen did not write: a scene (material, bed, cone), the run's
// dumps and its cone-force file, into a conepen run file (io/run_file.hpp), so that info,
// analyze and render read it as conepen's own runs.
//
//   frames   every timestep of the dumps (text `dump custom`: id, radius or diameter, x y z;
//            vx vy vz and omegax omegay omegaz where present, io/liggghts_dump.hpp), ordered by
//            timestep; each must hold the bed's grain ids and lie in the scene's box (x and y
//            extents bed.width, bed.depth, periodic; study/given_bed.hpp), positions shifted
//            and wrapped into [0, W) x [0, D) (LIGGGHTS dumps a grain that crossed a periodic
//            side outside the cell until its next neighbour-list build). A frame without
//            angular velocities stores none, and /bed_source/angular_velocity = 0 says so
//            (likewise velocities).
//   /bed     the earliest timestep is the bed, before the cone moves; measured as conepen's
//            own beds (core/bed_levels.hpp) about the scene's intruder.axis (default the box
//            centre): grains, mean_diameter, surface_z z_s, psi_bulk, axis_x, axis_y;
//            /bed_source the bed's dump (file, size, checksum, step, missing columns)
//   /series  the force file's samples (io/liggghts_force.hpp): step (or time / dt), time (the
//            file's, else dt step), force_x/y/z as written (the grains' force on the cone,
//            +z resisting the push: `fix mesh/surface/stress` f_ID[1..3]), kinetic_energy
//            and contact_count where the file has them
//   tip      tip_z = z_tip,0 - v dt (step - step_bed), z_tip,0 = z_s + start_gap (or
//            --tip-start-z), v the scene's speed; tip_depth = z_s - tip_z
//
// dt is the scene's (numerics.dt or dt_rayleigh, core/time_step.hpp) unless given. Refusals
// (InputError naming file and line): a force file without a needed column and no map for it,
// non-numeric data, steps that do not increase, a sample before the bed's step, dumps of other
// grain counts or ids, two dumps of one timestep, a dump box that does not match the scene.
// The run file is built in memory and written by RunWriter::finish(): nothing is half-written.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "io/liggghts_force.hpp"
#include "io/run_file.hpp"

namespace conepen::study {

struct ForeignImport {
    std::string scene_path;
    std::vector<std::string> dumps;
    std::string force_file;
    ForceColumns force_columns;
    std::optional<double> dt;           // [s]
    std::optional<double> tip_start_z;  // [m]
};

struct ForeignImportReport {
    std::int64_t grains = 0, bed_step = 0;
    std::size_t samples = 0, frames = 0;
    double surface_z = 0, psi_bulk = 0, dt = 0, tip_start_z = 0;  // [m], [-], [s], [m]
    bool velocity = true, angular_velocity = true;
};

// Reads the inputs into the run file out_path; the caller holds the run's lock.
ForeignImportReport import_foreign_liggghts_run(const ForeignImport& in,
                                                const std::string& out_path);

}  // namespace conepen::study
