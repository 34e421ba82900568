// The worker count of a parallel loop, passed to each loop explicitly: no
// process-wide OpenMP setting, so a run never changes another's threads.
#pragma once

#include <omp.h>

namespace semcollapse {

/// `threads` workers, or every core for 0 (Params::threads).
inline int thread_count(int threads) { return threads > 0 ? threads : omp_get_num_procs(); }

}  // namespace semcollapse
