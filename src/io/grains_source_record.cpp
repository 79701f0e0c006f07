#include "io/grains_source_record.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iterator>
#include <vector>

#include "core/error.hpp"
#include "io/h5.hpp"
#include "io/lookup3.hpp"

namespace conepen {

namespace {
constexpr const char* kGroup = "bed_source";
}  // namespace

void describe_file(const std::string& path, GrainsSource& s) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError({path, 0, ""}, "", "cannot open the file");
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), {});
    s.bytes = static_cast<std::int64_t>(bytes.size());
    s.checksum = fmt::format("lookup3:{:08x}", h5::lookup3(bytes.data(), bytes.size()));
}

void write_grains_source(hid_t file, const GrainsSource& s) {
    const h5::Handle g = h5::create_group(file, kGroup);
    h5::write_string(g.get(), "file", s.file);
    h5::write_string(g.get(), "format", s.format);
    h5::write_scalar(g.get(), "bytes", s.bytes, "1");
    h5::write_string(g.get(), "checksum", s.checksum);
    h5::write_scalar(g.get(), "step", s.step, "1");
    h5::write_string(g.get(), "missing", s.missing());
    h5::write_scalar(g.get(), "velocity", std::int64_t{s.velocity}, "1");
    h5::write_scalar(g.get(), "angular_velocity", std::int64_t{s.angular_velocity}, "1");
}

std::optional<GrainsSource> read_grains_source(hid_t file) {
    if (!h5::exists(file, kGroup)) return std::nullopt;
    const h5::Handle g = h5::open_group(file, kGroup);
    const auto integer = [&](const char* name) { return h5::read_ints(g.get(), name).at(0); };
    GrainsSource s;
    s.file = h5::read_string(g.get(), "file");
    s.format = h5::read_string(g.get(), "format");
    s.bytes = integer("bytes");
    s.checksum = h5::read_string(g.get(), "checksum");
    s.step = integer("step");
    s.velocity = integer("velocity") != 0;
    s.angular_velocity = integer("angular_velocity") != 0;
    return s;
}

}  // namespace conepen
