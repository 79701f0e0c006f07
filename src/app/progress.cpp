#include "app/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace conepen::app {

Progress::Progress(std::string task, bool quiet)
    : task_(std::move(task)),
      quiet_(quiet),
      tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() {
    if (!finished_ && tty_ && !quiet_) std::fputc('\n', stderr);
}

void Progress::print(double fraction, const std::string& detail, bool final) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (fraction >= 0 && first_fraction_ < 0) {
        first_fraction_ = fraction;
        first_ = now;
    }
    // Terminal: redraw at most 5 times a second. Log: a line every 10 s.
    if (!final && since < (tty_ ? 0.2 : 10.0)) return;
    last_ = now;
    std::string line;
    if (fraction >= 0) {
        const double eta = remaining_seconds(first_fraction_, fraction,
                                             std::chrono::duration<double>(now - first_).count());
        if (tty_) {
            const int width = 30, fill = static_cast<int>(std::round(fraction * width));
            line =
                fmt::format("\r{} [{}{}] {:5.1f} %  {} elapsed, ETA {}  {}", task_,
                            std::string(fill, '#'), std::string(width - fill, '.'), 100 * fraction,
                            format_duration(elapsed), format_duration(eta), detail);
        } else {
            line = fmt::format("{}: {:.1f} % after {}, ETA {}  {}\n", task_, 100 * fraction,
                               format_duration(elapsed), format_duration(eta), detail);
        }
    } else {
        line = tty_ ? fmt::format("\r{}: {} elapsed  {}", task_, format_duration(elapsed), detail)
                    : fmt::format("{}: {} elapsed  {}\n", task_, format_duration(elapsed), detail);
    }
    if (tty_) line += "\x1b[K";  // clear the rest of the line
    if (final && tty_) line += "\n";
    std::fputs(line.c_str(), stderr);
    std::fflush(stderr);
}

void Progress::update(double fraction, const std::string& detail) {
    print(fraction, detail, false);
}
void Progress::note(const std::string& detail) { print(-1, detail, false); }
void Progress::done(const std::string& detail) {
    if (finished_) return;
    finished_ = true;
    print(1.0, detail, true);
}

}  // namespace conepen::app
