// The HDF5 run file: round trip of every part, the incomplete marker, and clear errors for
// files that are missing, truncated, corrupted or from another tool.
#include "io/run_file.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/grains_source_record.hpp"
#include "io/h5.hpp"

namespace conepen {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
    const fs::path d =
        fs::temp_directory_path() / ("conepen_run_file_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

Frame sample_frame(int n) {
    Frame f;
    f.step = 1234;
    f.time = 0.5;
    f.tip_z = 0.04;
    f.tip_depth = 0.012;
    for (int i = 0; i < n; ++i) {
        f.id.push_back(n - i);
        f.radius.push_back(1e-3 + 1e-6 * i);
        for (int c = 0; c < 3; ++c) {
            f.position.push_back(0.01 * i + c * 1e-4);
            f.velocity.push_back(-0.05 * c + 1e-3 * i);
            f.angular_velocity.push_back(3.0 * c - i);
        }
    }
    return f;
}

std::string expect_input_error(const std::string& path) {
    try {
        RunReader r(path);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError for " << path;
    return {};
}

TEST(RunFile, RoundTripsSceneSeriesFramesAndProvenance) {
    const fs::path dir = temp_dir("roundtrip");
    const std::string path = (dir / "run.h5").string();
    Series s;
    for (int k = 0; k < 5; ++k) {
        s.step.push_back(100 * k);
        s.time.push_back(1e-3 * k);
        s.tip_z.push_back(0.05 - 1e-3 * k);
        s.tip_depth.push_back(1e-3 * k);
        s.force_x.push_back(0.1 * k);
        s.force_y.push_back(-0.1 * k);
        s.force_z.push_back(2.0 * k * k);
        s.kinetic_energy.push_back(1e-6 * k);
        s.contact_count.push_back(10 + k);
    }
    {
        RunWriter w(path);
        w.write_scene("name = \"x\"\n", "name = \"x\"\nkind = \"bed\"\n",
                      {{"intruder/half_angle", {0.5, "rad"}}, {"bed/width", {0.1, "m"}}});
        w.write_group_scalars("bed", {{"surface_z", {0.06, "m"}}});
        w.write_series(s);
        EXPECT_EQ(w.write_frame(sample_frame(50)), "000000");
        EXPECT_EQ(w.write_frame(sample_frame(3)), "000001");
        w.write_provenance({"0.1.0", "abc", "GNU 12", "host", "", 2, 12.5});
        EXPECT_FALSE(fs::exists(path));  // only the .partial exists before finish()
        w.finish();
    }
    EXPECT_TRUE(fs::exists(path));
    EXPECT_FALSE(fs::exists(path + ".partial"));
    RunReader r(path);
    EXPECT_EQ(r.status(), "complete");
    EXPECT_EQ(r.source_toml(), "name = \"x\"\n");
    EXPECT_EQ(r.scalar("scene", "intruder/half_angle"), 0.5);
    EXPECT_EQ(r.scalars("scene").at("bed/width").units, "m");
    EXPECT_EQ(r.scalar("bed", "surface_z"), 0.06);
    const Series t = r.series();
    EXPECT_EQ(t.force_z, s.force_z);
    EXPECT_EQ(t.contact_count, s.contact_count);
    EXPECT_EQ(t.step, s.step);
    ASSERT_EQ(r.frame_names(), (std::vector<std::string>{"000000", "000001"}));
    const Frame f = r.read_frame("000000"), g = sample_frame(50);
    EXPECT_EQ(f.id, g.id);
    EXPECT_EQ(f.position, g.position);
    EXPECT_EQ(f.velocity, g.velocity);
    EXPECT_EQ(f.angular_velocity, g.angular_velocity);
    EXPECT_EQ(f.step, 1234);
    EXPECT_EQ(f.tip_depth, 0.012);
    EXPECT_EQ(r.provenance().threads, 2);
    EXPECT_EQ(r.provenance().wall_s, 12.5);
    fs::remove_all(dir);
}

TEST(RunFile, EveryDatasetCarriesUnitsAndALongName) {
    const fs::path dir = temp_dir("units");
    const std::string path = (dir / "run.h5").string();
    {
        RunWriter w(path);
        w.write_scene("", "", {{"bed/width", {0.1, "m"}}});
        w.write_series(Series{});
        w.write_frame(sample_frame(4));
        write_grains_source(
            w.file(), GrainsSource{"bed.txt", "liggghts-dump", 12, "lookup3:0", 40, true, false});
        w.finish();
    }
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    struct Counts {
        int datasets = 0, with_units = 0, with_long_name = 0;
    } counters;
    H5Ovisit(
        f, H5_INDEX_NAME, H5_ITER_INC,
        [](hid_t obj, const char* name, const H5O_info_t* info, void* data) -> herr_t {
            auto* c = static_cast<Counts*>(data);
            if (info->type != H5O_TYPE_DATASET) return 0;
            ++c->datasets;
            if (H5Aexists_by_name(obj, name, "units", H5P_DEFAULT) > 0) ++c->with_units;
            if (H5Aexists_by_name(obj, name, "long_name", H5P_DEFAULT) > 0) ++c->with_long_name;
            return 0;
        },
        &counters);
    H5Fclose(f);
    EXPECT_GT(counters.datasets, 10);
    EXPECT_EQ(counters.with_units, counters.datasets);
    EXPECT_EQ(counters.with_long_name, counters.datasets);
    fs::remove_all(dir);
}

TEST(RunFile, UnfinishedRunIsRefusedAndNamed) {
    const fs::path dir = temp_dir("partial");
    const std::string path = (dir / "run.h5").string();
    {
        RunWriter w(path);
        w.write_series(Series{});
    }  // destroyed without finish(): a crash writes nothing
    EXPECT_FALSE(fs::exists(path));
    EXPECT_FALSE(fs::exists(path + ".partial"));
    // A partial file left by a write killed before its rename is named.
    { std::ofstream(path + ".partial") << "half"; }
    const std::string msg = expect_input_error(path);
    EXPECT_NE(msg.find("unfinished run left"), std::string::npos) << msg;
    // A file whose status says it did not finish is refused.
    {
        RunWriter w(path);
        w.write_series(Series{});
        w.finish();
    }
    {
        h5::MemoryFile f = h5::MemoryFile::copy_of(path);
        h5::write_attr(f.get(), "status", std::string("incomplete"));
        f.commit_to(path);
    }
    EXPECT_NE(expect_input_error(path).find("marked incomplete"), std::string::npos);
    EXPECT_NO_THROW(RunReader(path, /*allow_incomplete=*/true));
    fs::remove_all(dir);
}

// Texts are variable-length UTF-8 (h5py reads them as str), counts integers, and every dataset
// says what it is (long_name); the root states the conventions.
TEST(RunFile, TextsAreVariableLengthCountsIntegersAndDatasetsNamed) {
    const fs::path dir = temp_dir("types");
    const std::string path = (dir / "run.h5").string();
    {
        RunWriter w(path);
        w.write_scene("name = \"\xce\x98\"\n", "", {{"numerics/seed", count_entry(7)}});
        w.write_group_scalars("bed", {{"grains", count_entry(6727)}, {"surface_z", {0.06, "m"}}});
        Series s;
        s.step = {0};
        s.time = s.tip_z = s.tip_depth = s.force_x = s.force_y = s.force_z = {0.0};
        s.kinetic_energy = {0.0};
        s.contact_count = {3};
        w.write_series(s);
        w.finish();
    }
    h5::Handle f = h5::open_read_only(path);
    auto type_of = [&](const char* dataset) {
        h5::Handle ds(H5Dopen2(f.get(), dataset, H5P_DEFAULT));
        return h5::Handle(H5Dget_type(ds.get()));
    };
    EXPECT_GT(H5Tis_variable_str(type_of("scene/source_toml").get()), 0);
    EXPECT_EQ(H5Tget_cset(type_of("scene/source_toml").get()), H5T_CSET_UTF8);
    h5::Handle root_attr(H5Aopen(f.get(), "format", H5P_DEFAULT));
    EXPECT_GT(H5Tis_variable_str(h5::Handle(H5Aget_type(root_attr.get())).get()), 0);
    EXPECT_EQ(H5Tget_class(type_of("bed/grains").get()), H5T_INTEGER);
    EXPECT_EQ(H5Tget_class(type_of("scene/numerics/seed").get()), H5T_INTEGER);
    EXPECT_EQ(H5Tget_class(type_of("bed/surface_z").get()), H5T_FLOAT);
    h5::Handle zp(H5Dopen2(f.get(), "series/tip_depth", H5P_DEFAULT));
    EXPECT_EQ(h5::read_attr_string(zp.get(), "long_name"),
              "z_p, depth of the cone tip below the initial free surface z_s (positive downwards)");
    EXPECT_NE(h5::read_attr_string(f.get(), "conventions").find("F_z > 0 points up"),
              std::string::npos);
    f.reset();
    RunReader r(path);
    EXPECT_EQ(r.source_toml(), "name = \"\xce\x98\"\n");
    const ScalarTable bed = r.scalars("bed");
    EXPECT_TRUE(bed.at("grains").integer);
    EXPECT_EQ(bed.at("grains").value, 6727.0);
    EXPECT_FALSE(bed.at("surface_z").integer);
    EXPECT_EQ(r.scalar("scene", "numerics/seed"), 7.0);
    EXPECT_GT(r.verify(), 10u);
    fs::remove_all(dir);
}

// Files of run format 1 hold fixed-length texts and counts as doubles: they still read.
TEST(RunFile, FormatOneTextsAndFloatCountsStillRead) {
    const fs::path dir = temp_dir("format1");
    const std::string path = (dir / "run.h5").string();
    const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    auto fixed = [](const std::string& text) {
        const hid_t t = H5Tcopy(H5T_C_S1);
        H5Tset_size(t, text.size());
        return t;
    };
    auto put_attr = [&](hid_t obj, const char* name, const std::string& text) {
        const hid_t t = fixed(text), sp = H5Screate(H5S_SCALAR);
        const hid_t a = H5Acreate2(obj, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(a, t, text.data());
        H5Aclose(a);
        H5Sclose(sp);
        H5Tclose(t);
    };
    put_attr(f, "format", "conepen-run");
    put_attr(f, "status", "complete");
    const std::int64_t one = 1;
    const hid_t sp = H5Screate(H5S_SCALAR);
    const hid_t v = H5Acreate2(f, "format_version", H5T_STD_I64LE, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(v, H5T_NATIVE_INT64, &one);
    H5Aclose(v);
    const hid_t scene = H5Gcreate2(f, "scene", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const std::string toml = "name = \"old\"\n";
    const hid_t t = fixed(toml);
    const hid_t ds = H5Dcreate2(scene, "source_toml", t, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, toml.data());
    H5Dclose(ds);
    H5Tclose(t);
    H5Gclose(scene);
    const hid_t bed = H5Gcreate2(f, "bed", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const double grains = 6727.0;
    const hid_t g =
        H5Dcreate2(bed, "grains", H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(g, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &grains);
    put_attr(g, "units", "1");
    H5Dclose(g);
    H5Gclose(bed);
    H5Sclose(sp);
    H5Fclose(f);

    RunReader r(path);
    EXPECT_EQ(r.status(), "complete");
    EXPECT_EQ(r.source_toml(), toml);
    const ScalarTable b = r.scalars("bed");
    EXPECT_EQ(b.at("grains").value, 6727.0);
    EXPECT_EQ(b.at("grains").units, "1");
    EXPECT_FALSE(b.at("grains").integer);
    EXPECT_EQ(r.verify(), 2u);  // no text_heaps in a format 1 file: its texts are compact
    fs::remove_all(dir);
}

// The bytes of a text lie in HDF5's global heap, outside every checksum of HDF5: a flipped bit
// there is caught by the heaps' checksums (text_heaps) when the file is opened, before HDF5
// parses the heap, by the reader and by the copy a writer starts from.
TEST(RunFile, FlippedBitInATextIsReportedAsCorruption) {
    const fs::path dir = temp_dir("text_flip");
    const std::string path = (dir / "run.h5").string();
    const std::string marker = "only-here-a-text-to-flip";
    {
        RunWriter w(path);
        w.write_scene(marker, "", {});
        w.finish();
    }
    EXPECT_EQ(RunReader(path).source_toml(), marker);
    std::string bytes;
    {
        std::ifstream in(path, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    const std::size_t at = bytes.find(marker);
    ASSERT_NE(at, std::string::npos);
    ASSERT_EQ(bytes.find(marker, at + 1), std::string::npos);
    const std::size_t heap = bytes.rfind("GCOL", at);
    ASSERT_NE(heap, std::string::npos);
    for (const std::size_t flip : {at + 5, heap + 9, heap + 20}) {  // text, heap size, object
        std::string bad = bytes;
        bad[flip] ^= 0x02;
        std::ofstream(path, std::ios::binary | std::ios::trunc) << bad;
        const std::string error = expect_input_error(path);
        EXPECT_NE(error.find("corrupted"), std::string::npos) << error;
        EXPECT_NE(error.find("global heap at byte"), std::string::npos) << error;
        EXPECT_THROW(h5::MemoryFile::copy_of(path), InputError);
    }
    fs::remove_all(dir);
}

TEST(RunFile, TruncatedCorruptedAndForeignFilesGiveClearErrors) {
    const fs::path dir = temp_dir("bad");
    const std::string good = (dir / "good.h5").string();
    {
        RunWriter w(good);
        w.write_frame(sample_frame(2000));
        w.finish();
    }
    const auto size = fs::file_size(good);
    // Truncated: the first half of a valid file.
    const std::string cut = (dir / "cut.h5").string();
    fs::copy_file(good, cut);
    fs::resize_file(cut, size / 2);
    EXPECT_NE(expect_input_error(cut).find("truncated"), std::string::npos);
    // Not HDF5 at all.
    const std::string text = (dir / "text.h5").string();
    std::ofstream(text) << "this is not a run file\n";
    EXPECT_NE(expect_input_error(text).find("not an HDF5 file"), std::string::npos);
    // HDF5, but from another tool.
    const std::string other = (dir / "other.h5").string();
    H5Fclose(H5Fcreate(other.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    EXPECT_NE(expect_input_error(other).find("not a conepen run file"), std::string::npos);
    EXPECT_NE(expect_input_error((dir / "missing.h5").string()).find("not found"),
              std::string::npos);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace conepen
