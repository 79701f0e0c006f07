// Where and when a result was made, for provenance: the UTC time stamp (ISO 8601), the host
// name and the CPU model (from /proc/cpuinfo; empty where the system has none).
#pragma once

#include <optional>
#include <string>

namespace conepen {

// Memory a new allocation can still get [bytes]: MemAvailable of /proc/meminfo, or less where a
// cgroup (v2) limit leaves less; nullopt where neither can be read.
std::optional<double> available_memory_bytes();

std::string utc_timestamp();  // e.g. "2026-12-13T20:24:37Z"
std::string host_name();
std::string cpu_model();

}  // namespace conepen
