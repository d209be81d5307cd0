// ShutdownSignal: an async-signal-safe semaphore posted by the handler.
#include "passid/dds/shutdown_signal.hpp"

#include <semaphore.h>
#include <signal.h>

#include <atomic>
#include <cerrno>
#include <ctime>
#include <mutex>

namespace passid::dds {

namespace {
std::atomic<bool> g_requested{false};
sem_t g_semaphore;
std::once_flag g_once;

void onSignal(int) {
  g_requested.store(true);
  sem_post(&g_semaphore);  // async-signal-safe
}

void init() {
  std::call_once(g_once, [] { sem_init(&g_semaphore, 0, 0); });
}
}  // namespace

void ShutdownSignal::install() {
  init();
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool ShutdownSignal::requested() {
  return g_requested.load();
}

void ShutdownSignal::request() {
  init();
  g_requested.store(true);
  sem_post(&g_semaphore);
}

bool ShutdownSignal::waitFor(std::chrono::milliseconds timeout) {
  init();
  if (g_requested.load()) return true;
  timespec deadline{};
  clock_gettime(CLOCK_REALTIME, &deadline);
  const long long ns = deadline.tv_nsec + static_cast<long long>(timeout.count()) * 1000000LL;
  deadline.tv_sec += static_cast<time_t>(ns / 1000000000LL);
  deadline.tv_nsec = static_cast<long>(ns % 1000000000LL);
  while (sem_timedwait(&g_semaphore, &deadline) != 0) {
    if (errno != EINTR) break;
  }
  if (g_requested.load()) {
    sem_post(&g_semaphore);  // keep it posted for other waiters
    return true;
  }
  return false;
}

}  // namespace passid::dds
