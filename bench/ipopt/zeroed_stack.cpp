#include "ipopt/zeroed_stack.hpp"

#include <pthread.h>
#include <sys/mman.h>

#include <cstring>
#include <stdexcept>

namespace trajgen::ipopt {

namespace {

constexpr size_t kStackBytes = size_t(8) << 20;  // as a default main-thread stack

void* stack_memory() {  // one mapping per process, re-zeroed for every call
  static void* memory = [] {
    void* p = mmap(nullptr, kStackBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::runtime_error("run_on_zeroed_stack: cannot map a stack");
    return p;
  }();
  return memory;
}

void* trampoline(void* arg) {
  (*static_cast<const std::function<void()>*>(arg))();
  return nullptr;
}

}  // namespace

void run_on_zeroed_stack(const std::function<void()>& job) {
  void* stack = stack_memory();
  std::memset(stack, 0, kStackBytes);
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstack(&attr, stack, kStackBytes);
  pthread_t thread;
  const int rc = pthread_create(&thread, &attr, trampoline, const_cast<std::function<void()>*>(&job));
  pthread_attr_destroy(&attr);
  if (rc != 0) throw std::runtime_error("run_on_zeroed_stack: cannot start a thread");
  pthread_join(thread, nullptr);
}

}  // namespace trajgen::ipopt
