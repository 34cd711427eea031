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

std::mutex probe_mutex;
int largest_started = 1;  // the largest team known to start, guarded by probe_mutex

// Starts team - 1 threads that all live at once (they wait on `hold`), as the
// runtime's team would, and returns how many of the team could run (>= 1).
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
    started.reserve(static_cast<std::size_t>(team - 1));
    std::lock_guard<std::mutex> waiting(hold);
    for (int k = 1; k < team; ++k) {
      pthread_t thread;
      auto wait = [](void*) -> void* {
        std::lock_guard<std::mutex> released(hold);
        return nullptr;
      };
      if (pthread_create(&thread, &attributes, +wait, nullptr) != 0) break;
      started.push_back(thread);
    }
    team_started = static_cast<int>(started.size()) + 1;
  } catch (...) {  // no room for the list of threads: the threads started so far
    team_started = static_cast<int>(started.size()) + 1;
  }
  for (pthread_t thread : started) pthread_join(thread, nullptr);
  pthread_attr_destroy(&attributes);
  return team_started;
}

}  // namespace

int processors() { return std::max(1, omp_get_num_procs()); }

int startable_threads(int requested, int limit) {
  const int team = std::clamp(requested > 0 ? requested : processors(), 1, std::max(1, limit));
  std::lock_guard<std::mutex> lock(probe_mutex);
  if (team <= largest_started) return team;
  const int started = probe(team);
  largest_started = std::max(largest_started, started);
  return started;
}

}  // namespace pdem
