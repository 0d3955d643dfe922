// How the programs take memory from the kernel. On the virtual machines this runs on, the
// first touch of a fresh 4 KiB page costs about 16 us, so filling a 35 MB field once cost
// 0.14 s in page faults alone, several times the cost of reading it from the file
// (docs/benchmarks.md). Two rules keep faults rare:
// - large arrays (forecast fields, value functions: tens to hundreds of MB) are asked for in
//   transparent huge pages; most kernels ship THP in "madvise" mode, so the advice has to
//   come from the program;
// - memory freed by smaller buffers (a few time steps read at a time) stays with the process
//   for the next ones, instead of glibc returning it to the kernel and faulting it back in.
//
// This replaces the global operator new (a replaceable function, [new.delete]); the
// default operator delete calls free(), which accepts memory from aligned_alloc.
// Not in a sanitizer build (make sanitize): AddressSanitizer brings its own allocator, and an
// operator new of ours beside its operator delete is a mismatch it reports at every free.
// gcc says so with __SANITIZE_ADDRESS__, clang (make fuzz, the smoke of make test) with
// __has_feature.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TIDEPLAN_ADDRESS_SANITIZER 1
#endif
#endif
#if !defined(__SANITIZE_ADDRESS__) && !defined(TIDEPLAN_ADDRESS_SANITIZER)
#include <malloc.h>
#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kLarge = std::size_t(8) << 20;  // below this, faults are cheap in total

void* allocate(std::size_t size) {
  if (size >= kLarge) {
    const std::size_t rounded = (size + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (p) madvise(p, rounded, MADV_HUGEPAGE);  // advice only: 4 KiB pages if refused
    return p;
  }
  return std::malloc(size == 0 ? 1 : size);
}

// Below kLarge, glibc serves every size from its heap (no mmap per buffer), and it keeps up
// to 256 MB of freed heap for reuse.
const int kHeapPolicy = [] {
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(kLarge));
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  return 0;
}();

}  // namespace

void* operator new(std::size_t size) {
  for (;;) {
    if (void* p = allocate(size)) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

#endif  // !__SANITIZE_ADDRESS__
