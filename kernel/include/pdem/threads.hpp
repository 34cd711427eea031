// SPDX-License-Identifier: MIT
#pragma once
// How many OpenMP threads a team gets. OpenMP's runtime (libgomp) ends the
// process when it cannot create a thread (exit(1), "Thread creation
// failed"), which a library must never do to its host; so before a team of
// more threads than any earlier one runs, pdem starts that many threads of
// the runtime's stack size itself, and where the system refuses some, the
// team is as large as the system allowed.

namespace pdem {

// The largest team a System takes (SystemConfig::threads).
inline constexpr int max_kernel_threads = 256;

// The processors OpenMP may run on (omp_get_num_procs(), at least 1).
int processors();

// The team for `requested` threads (0: processors()): as many as asked, at
// most `limit`, fewer only where the system cannot start them (then as many
// as it could, at least 1). Thread-safe; each larger team is tried once per
// process (the runtime keeps its threads).
int startable_threads(int requested, int limit = max_kernel_threads);

}  // namespace pdem
