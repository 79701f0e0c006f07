// A wall time for people: "42 s", "28 min 07 s", "3 h 05 min". Rounded to the shown unit
// before it is split, so 59.6 s reads "1 min 00 s", never "60 s" or "0 min 60 s".
#pragma once

#include <string>

namespace conepen {

std::string format_duration(double seconds);  // "--" for negative or non-finite input

}  // namespace conepen
