// SPDX-License-Identifier: MIT
#pragma once
// How many OpenMP threads a team gets. OpenMP's runtime (libgomp) ends the
// process when it cannot create a thread (exit(1), "Thread creation
// failed"), which a library must never do to its host; so before a team of
// more threads than any earlier one of the calling thread runs, pdem starts
// that many threads (and one to spare) of the runtime's stack size itself,
// and where the system refuses some, the team is as large as it allowed.
// A limit reached between the trial and the team can still end the process.

namespace pdem {

// The largest team a System takes (SystemConfig::threads).
inline constexpr int max_kernel_threads = 256;

// The processors OpenMP may run on (omp_get_num_procs(), at least 1).
int processors();

// The team for `requested` threads (0: processors()): as many as asked, at
// most `limit`, fewer only where the system cannot start them (then as many
// as it could, at least 1). Thread-safe; what was tried is remembered per
// calling thread, as the runtime keeps a pool of threads per calling thread.
int startable_threads(int requested, int limit = max_kernel_threads);

}  // namespace pdem
