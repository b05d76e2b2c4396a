// The CLI's replacement operator new / delete: malloc and free with a thread's live and peak bytes
// counted (malloc_usable_size, so frees need no size). Plain thread_local integers: no
// initialisation order, no locks.
#include "heap_meter.hpp"

#include <malloc.h>

#include <algorithm>
#include <cstdlib>
#include <new>

namespace {

thread_local long long live_bytes = 0;
thread_local long long peak_bytes = 0;
thread_local long long base_bytes = 0;

void* counted(void* p) {
  if (!p) throw std::bad_alloc();
  live_bytes += static_cast<long long>(malloc_usable_size(p));
  if (live_bytes > peak_bytes) peak_bytes = live_bytes;
  return p;
}

void uncounted(void* p) noexcept {
  if (!p) return;
  live_bytes -= static_cast<long long>(malloc_usable_size(p));
  std::free(p);
}

void* alignedAlloc(std::size_t n, std::align_val_t a) {
  void* p = nullptr;
  const std::size_t align = std::max(static_cast<std::size_t>(a), sizeof(void*));
  return posix_memalign(&p, align, n == 0 ? 1 : n) == 0 ? p : nullptr;
}

}  // namespace

namespace tensegrone::cli::heap_meter {

void restart() { base_bytes = peak_bytes = live_bytes; }

double peakMiB() { return static_cast<double>(peak_bytes - base_bytes) / (1024.0 * 1024.0); }

}  // namespace tensegrone::cli::heap_meter

void* operator new(std::size_t n) { return counted(std::malloc(n == 0 ? 1 : n)); }
void* operator new[](std::size_t n) { return counted(std::malloc(n == 0 ? 1 : n)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return counted(std::malloc(n == 0 ? 1 : n));
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void* operator new(std::size_t n, std::align_val_t a) { return counted(alignedAlloc(n, a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted(alignedAlloc(n, a)); }
void operator delete(void* p) noexcept { uncounted(p); }
void operator delete[](void* p) noexcept { uncounted(p); }
void operator delete(void* p, std::size_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::size_t) noexcept { uncounted(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { uncounted(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { uncounted(p); }
void operator delete(void* p, std::align_val_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::align_val_t) noexcept { uncounted(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { uncounted(p); }
