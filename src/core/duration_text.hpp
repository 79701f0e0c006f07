// A wall time for people: "42 s", "28 min 07 s", "3 h 05 min". Rounded to the shown unit
// before it is split, so 59.6 s reads "1 min 00 s", never "60 s" or "0 min 60 s".
#pragma once

#include <string>

namespace conepen {

std::string format_duration(double seconds);  // "--" for negative or non-finite input

// The time left to finish work that went from fraction `from` to fraction `now` (both in
// [0, 1]) in `seconds`, at that rate: (1 - now) seconds / (now - from). NaN until the work has
// moved; 0 once it is done. A run resumed from a checkpoint at 40 % starts with from = 0.4, so it
// is not credited with the 40 % done before it started.
double remaining_seconds(double from, double now, double seconds);

}  // namespace conepen
