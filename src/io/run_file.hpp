// The HDF5 run file: one run = one .h5 file, the contract between simulate, analyze, render
// and report. Layout (also in src/io/README.md, "Run files"):
//
//   /                      attrs: format = "conepen-run", format_version, status
//                          ("incomplete" until finish(), then "complete"), created (UTC),
//                          conventions (axes and signs), text_heaps (io/h5.hpp)
//   every dataset          attrs units and long_name (its meaning in the paper's symbols,
//                          io/long_names.hpp); texts are variable-length UTF-8, counts int64
//   /scene/source_toml     the scene file as written (string)
//   /scene/resolved_toml   the scene with every include resolved (string)
//   /scene/<table>/<key>   scalar datasets of the resolved scene, each with `units`
//                          (e.g. /scene/intruder/half_angle [rad], /scene/bed/width [m])
//   /bed/<key>             measured bed properties (surface_z [m], psi_bulk [1], ...)
//   /bed_source/<key>      a given or imported bed's file: file, format, bytes, checksum, step,
//                          missing, velocity, angular_velocity (io/grains_source_record.hpp)
//   /series/<name>         time series, one sample per force_every steps, each with `units`:
//                          step [1], time [s], tip_z [m], tip_depth [m], force_x/y/z [N]
//                          (force of the grains on the cone; +z resists the push),
//                          kinetic_energy [J], contact_count [1]
//   /frames/NNNNNN/        attrs step, time, tip_z, tip_depth; datasets id [1], radius [m],
//                          position [m] (N x 3), velocity [m/s], angular_velocity [rad/s]
//                          (each only if the scene's outputs.fields stores it);
//                          chunked and deflate-compressed
//   /provenance            attrs conepen_version, git_commit, compiler, threads, wall_s,
//                          host, date
//   /analysis/...          written by `conepen analyze`
//
// A writer builds the file in memory and writes it in finish() (to "<path>.partial", flushed to
// the disk and renamed to <path>): a crash or a full disk never leaves a file at <path> that
// looks complete, and never touches an older file there. Arrays carry Fletcher32 checksums and
// all metadata the checksums of HDF5's 1.10 format (io/h5.hpp): a reader reports a flipped bit
// as corruption naming the dataset. A reader refuses files whose format is not
// conepen-run and, unless asked to accept them, files whose status is not "complete".
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "io/frame.hpp"

namespace conepen {

// 2: texts are variable-length UTF-8 (their heaps checksummed in /@text_heaps), counts are
// integers, every dataset has a long_name and the root a `conventions` text. Version 1 files
// still read.
inline constexpr int kRunFormatVersion = 2;

// Column store of the time series. All vectors have the same length.
struct Series {
    std::vector<std::int64_t> step;
    std::vector<double> time, tip_z, tip_depth, force_x, force_y, force_z, kinetic_energy;
    std::vector<std::int64_t> contact_count;
    // Peak contact overlap delta / min(r_i, r_j) since the previous sample [-]; empty when the
    // source does not record it (a LIGGGHTS import, a run file older than this dataset).
    std::vector<double> max_overlap;
    std::size_t size() const { return time.size(); }
};

// A named scalar with its unit, for /scene and /bed groups. A count, id, seed or flag is an
// integer: stored as a 64-bit integer dataset (older files hold it as a double, and read back
// with integer = false).
struct ScalarEntry {
    double value = 0.0;
    std::string units;  // "m", "rad", "1", ...
    bool integer = false;
};
// An integer entry: a count ("1"), a seed, a flag (0 or 1).
inline ScalarEntry count_entry(std::int64_t n) { return {static_cast<double>(n), "1", true}; }
using ScalarTable = std::map<std::string, ScalarEntry>;  // key: "intruder/half_angle"

struct Provenance {
    std::string conepen_version, git_commit, compiler, host, date;
    int threads = 1;
    double wall_s = 0.0;
};

// The /series and /frames/NNNNNN layouts on their own, for any open HDF5 group (the run file,
// and the checkpoint files that hold a running run's frames and series). `where` names the
// file and group in error messages.
void write_series_to(hid_t group, const Series& s);
Series read_series_from(hid_t group, const std::string& file);
void write_frame_to(hid_t group, const Frame& f);
Frame read_frame_from(hid_t group, const std::string& file, const std::string& key);

// True when `path` is an HDF5 file whose root says format = "conepen-run" (complete or not).
bool is_conepen_run_file(const std::string& path);
// A run file may replace an earlier run file, never a folder or any other file: InputError
// (key "-o") when `path` is one of those.
void check_run_output_path(const std::string& path);

class RunWriter {
  public:
    // Starts the file in memory; nothing is written to `path` before finish().
    explicit RunWriter(std::string path);
    ~RunWriter();  // discards the file if finish() was not called
    RunWriter(const RunWriter&) = delete;
    RunWriter& operator=(const RunWriter&) = delete;

    void write_scene(const std::string& source_toml, const std::string& resolved_toml,
                     const ScalarTable& scalars);
    void write_group_scalars(const std::string& group, const ScalarTable& scalars);
    void write_series(const Series& s);       // replaces /series
    std::string write_frame(const Frame& f);  // returns the frame's name "NNNNNN"
    void write_provenance(const Provenance& p);
    // The open file, for groups of other writers (the sandpile's record) before finish().
    hid_t file() const;
    // Marks the file complete and writes it (partial file, fsync, rename, fsync of the
    // folder). Throws RuntimeFailure naming the file and the cause when the disk refuses it.
    void finish();

    const std::string& path() const { return path_; }

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::string path_;
    int frames_ = 0;
};

class RunReader {
  public:
    // Throws InputError when the file is missing, unreadable, not a conepen run, or (unless
    // allow_incomplete) not marked complete.
    explicit RunReader(const std::string& path, bool allow_incomplete = false);
    ~RunReader();
    RunReader(const RunReader&) = delete;
    RunReader& operator=(const RunReader&) = delete;

    const std::string& path() const { return path_; }
    std::string status() const;
    std::string source_toml() const;
    std::string resolved_toml() const;
    ScalarTable scalars(const std::string& group) const;                    // "scene", "bed"
    double scalar(const std::string& group, const std::string& key) const;  // throws if absent
    bool has_scalar(const std::string& group, const std::string& key) const;
    Series series() const;
    std::vector<std::string> frame_names() const;  // sorted
    Frame read_frame(const std::string& name) const;
    Provenance provenance() const;
    // Reads every dataset and attribute back (HDF5 checks each checksum on the way); returns
    // how many datasets it read. InputError naming the object when one is corrupted.
    std::size_t verify() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::string path_;
};

}  // namespace conepen
