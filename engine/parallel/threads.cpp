#include "parallel/threads.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sphlua {

void set_threads(int n) {
#ifdef _OPENMP
  omp_set_num_threads(n < 1 ? 1 : n);
#else
  (void)n;
#endif
}

int threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

int thread_index() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

bool threads_available() {
#ifdef _OPENMP
  return true;
#else
  return false;
#endif
}

}  // namespace sphlua
