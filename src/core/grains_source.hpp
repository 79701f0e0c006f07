// Where the grains of a given bed came from (scene key bed.grains, study/given_bed.hpp; the
// bed of a LIGGGHTS import): the file, its size and checksum, the timestep it holds, and which
// per-grain columns it lacked. Stored as /bed_source in the run file (io/grains_source_record.hpp).
#pragma once

#include <cstdint>
#include <string>

namespace conepen {

struct GrainsSource {
    std::string file;    // as the scene resolved it
    std::string format;  // "liggghts-dump" or "conepen-run"
    std::int64_t bytes = 0;
    std::string checksum;          // "lookup3:xxxxxxxx" of the file's bytes
    std::int64_t step = 0;         // the timestep (dump) or frame step (run file) taken
    bool velocity = true;          // the file gave velocities (else they are zero)
    bool angular_velocity = true;  // the file gave angular velocities (else zero or absent)
    // The missing columns, "vx vy vz omegax omegay omegaz" or a part of it; empty: none.
    std::string missing() const {
        std::string m = velocity ? "" : "vx vy vz";
        if (!angular_velocity) m += m.empty() ? "omegax omegay omegaz" : " omegax omegay omegaz";
        return m;
    }
};

}  // namespace conepen
