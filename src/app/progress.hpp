// Progress of long work on stderr: a bar with ETA when stderr is a terminal, plain lines every
// few seconds otherwise (cluster logs), nothing with --quiet.
#pragma once

#include <chrono>
#include <string>

#include "core/duration_text.hpp"
#include "study/run_options.hpp"

namespace conepen::app {

// The study library asks for it through RunOptions::progress (none with --quiet).
class Progress final : public study::ProgressSink {
  public:
    explicit Progress(std::string task, bool quiet = false);
    ~Progress() override;
    // fraction in [0, 1]; `detail` is a short status (e.g. "z_p = 12.3 mm").
    void update(double fraction, const std::string& detail) override;
    // Work of unknown length: shows elapsed time and the detail.
    void note(const std::string& detail) override;
    void done(const std::string& detail) override;

  private:
    void print(double fraction, const std::string& detail, bool final);
    std::string task_;
    bool quiet_, tty_, finished_ = false;
    std::chrono::steady_clock::time_point start_, last_;
    // The first fraction reported and when: the ETA comes from the rate since then, so that work
    // resumed from a checkpoint at 40 % is not credited with the 40 % it did not do.
    double first_fraction_ = -1;
    std::chrono::steady_clock::time_point first_;
};

}  // namespace conepen::app
