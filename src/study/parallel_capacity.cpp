#include "study/parallel_capacity.hpp"

#include <omp.h>

#include <algorithm>
#include <vector>

namespace conepen::study {

namespace {

// Eight independent chains of x <- x c + d: a core's multiply-add units stay busy, no memory
// is touched, and the result depends on every step (so the work is not optimised away).
double arithmetic(long steps) {
    double x[8] = {1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7};
    for (long k = 0; k < steps; ++k)
        for (double& v : x) v = v * 0.999999 + 1e-6;
    double sum = 0;
    for (const double v : x) sum += v;
    return sum;
}

constexpr long kSteps = 20'000'000;

volatile double g_sink = 0;  // the probes' results, kept so that no compiler drops the work

}  // namespace

ParallelCapacity measure_parallel_capacity(int repeats) {
    std::vector<ParallelCapacity> runs;
    double sink = 0;
    for (int r = 0; r < std::max(1, repeats); ++r) {
        ParallelCapacity c;
        double t0 = omp_get_wtime();
        sink += arithmetic(kSteps);
        c.one_thread_s = omp_get_wtime() - t0;
        t0 = omp_get_wtime();
#pragma omp parallel num_threads(2) reduction(+ : sink)
        sink += arithmetic(kSteps);
        c.two_threads_s = omp_get_wtime() - t0;
        c.capacity = 2.0 * c.one_thread_s / c.two_threads_s;
        runs.push_back(c);
    }
    std::sort(runs.begin(), runs.end(), [](const ParallelCapacity& a, const ParallelCapacity& b) {
        return a.capacity < b.capacity;
    });
    g_sink = sink;
    return runs[runs.size() / 2];
}

}  // namespace conepen::study
