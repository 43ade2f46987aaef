// The engine's thread count. OpenMP when the build has it (SPHLUA_OPENMP),
// else one thread; every parallel loop of the engine takes its team size
// from here, so a run's results depend only on this number (see
// parallel/thread_buffers.hpp for why they do).
#pragma once

namespace sphlua {

// Threads the engine uses from now on; n >= 1 (callers check user input).
void set_threads(int n);
// The current thread count: set_threads(), else OMP_NUM_THREADS, else all cores.
int threads();
// The calling thread's number in its parallel region (0 outside one).
int thread_index();
// Whether the engine was built with OpenMP.
bool threads_available();

}  // namespace sphlua
