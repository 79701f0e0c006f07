// How much of a second core the machine gives now: the ceiling of any 2-thread speed-up
// measured beside it. On a shared or virtual machine the second core's share varies in spells
// (the reference push's paired 2-thread speed-up was measured at 2.0x and at 1.4x with one
// binary, within minutes), so `conepen bench` prints this probe before and after its own
// 2-thread figures, and an engine's speed-up is read against it.
//
// The probe is the same fixed arithmetic on one thread, then on each of two threads at once
// (eight independent multiply-add chains per thread, which keep a core's floating-point units
// busy and touch no memory): capacity = 2 t_1 / t_2, 2.0 where both threads run at full speed,
// 1.0 where the two share one core. It measures the cores, not the memory bus, which the
// engine also uses.
#pragma once

namespace conepen::study {

struct ParallelCapacity {
    double one_thread_s = 0;   // [s] the work on one thread
    double two_threads_s = 0;  // [s] the same work on each of two threads at once
    double capacity = 0;       // 2 one_thread_s / two_threads_s [1]
};

// The probe, `repeats` times in turn (one thread, then two), kept at the median capacity;
// about 0.2 s per repeat on a 3 GHz core.
ParallelCapacity measure_parallel_capacity(int repeats = 3);

}  // namespace conepen::study
