// SPDX-License-Identifier: MIT
#include "pdem/threads.hpp"

#include <omp.h>
#include <pthread.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

namespace pdem {
namespace {

// The stack size libgomp gives its threads: OMP_STACKSIZE or GOMP_STACKSIZE
// ("size[B|K|M|G]", kilobytes by default), else 0, the default of pthreads
// (the stack limit), which libgomp keeps too.
std::size_t runtime_stack_bytes() {
  for (const char* name : {"OMP_STACKSIZE", "GOMP_STACKSIZE"}) {
    const char* text = std::getenv(name);
    if (!text || !*text) continue;
    char* end = nullptr;
    const unsigned long long size = std::strtoull(text, &end, 10);
    while (*end && std::isspace(static_cast<unsigned char>(*end))) ++end;
    unsigned long long unit = 1024;
    switch (std::toupper(static_cast<unsigned char>(*end))) {
      case 'B':
        unit = 1;
        break;
      case 'M':
        unit = 1024ull * 1024;
        break;
      case 'G':
        unit = 1024ull * 1024 * 1024;
        break;
      default:
        break;
    }
    return static_cast<std::size_t>(size * unit);
  }
  return 0;
}

// libgomp keeps a pool of threads per thread that opens a parallel region,
// so what is known is known per host thread: the largest team that started
// from it, and the smallest the system refused.
thread_local int largest_started = 1;
thread_local int smallest_refused = 0;  // 0: none yet

// Starts team threads that all live at once (they wait on `hold`): the
// runtime's team - 1 and one to spare, for the runtime's own per-thread
// data; returns how many of the team could run (>= 1).
int probe(int team) {
  pthread_attr_t attributes;
  if (pthread_attr_init(&attributes) != 0) return 1;
  const std::size_t stack = runtime_stack_bytes();
  if (stack > 0 && pthread_attr_setstacksize(&attributes, stack) != 0) {
    pthread_attr_destroy(&attributes);
    return 1;
  }
  static std::mutex hold;
  std::vector<pthread_t> started;
  int team_started = 1;
  try {
    started.reserve(static_cast<std::size_t>(team));
    std::lock_guard<std::mutex> waiting(hold);
    for (int k = 0; k < team; ++k) {
      pthread_t thread;
      auto wait = [](void*) -> void* {
        std::lock_guard<std::mutex> released(hold);
        return nullptr;
      };
      if (pthread_create(&thread, &attributes, +wait, nullptr) != 0) break;
      started.push_back(thread);
    }
    team_started = std::max(1, static_cast<int>(started.size()));
  } catch (...) {  // no room for the list of threads: the threads started so far
    team_started = std::max(1, static_cast<int>(started.size()));
  }
  for (pthread_t thread : started) pthread_join(thread, nullptr);
  pthread_attr_destroy(&attributes);
  return team_started;
}

}  // namespace

int processors() { return std::max(1, omp_get_num_procs()); }

int startable_threads(int requested, int limit) {
  const int team = std::clamp(requested > 0 ? requested : processors(), 1, std::max(1, limit));
  if (team <= largest_started) return team;
  if (smallest_refused > 0 && team >= smallest_refused) return largest_started;
  const int started = probe(team);
  if (started < team) smallest_refused = smallest_refused > 0 ? std::min(smallest_refused, team) : team;
  largest_started = std::max(largest_started, started);
  return started;
}

}  // namespace pdem
