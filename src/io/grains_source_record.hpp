// /bed_source of a run file: where a given bed's grains came from (core/grains_source.hpp).
//
//   /bed_source/file              the file as the scene named it, resolved (string)
//   /bed_source/format            "liggghts-dump" or "conepen-run" (string)
//   /bed_source/bytes             its size [1]
//   /bed_source/checksum          "lookup3:xxxxxxxx" of its bytes (string)
//   /bed_source/step              the timestep (frame step) taken [1]
//   /bed_source/missing           the per-grain columns it lacked, "" for none (string)
//   /bed_source/velocity          1 when it gave velocities, 0 when they were set to zero [1]
//   /bed_source/angular_velocity  1 when it gave angular velocities, else 0 [1]
#pragma once

#include <hdf5.h>

#include <optional>
#include <string>

#include "core/grains_source.hpp"

namespace conepen {

// Size and lookup3 checksum of the file at `path` into `s` (InputError when unreadable).
void describe_file(const std::string& path, GrainsSource& s);

void write_grains_source(hid_t file, const GrainsSource& s);
// nullopt when the file has no /bed_source (a bed conepen prepared).
std::optional<GrainsSource> read_grains_source(hid_t file);

}  // namespace conepen
