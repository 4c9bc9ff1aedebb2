// Start-up for running the test image's code under qemu-arm (Linux user mode) to count the
// instructions of a control tick: the same Cortex-M0+ (ARMv6-M Thumb) code, which is a subset of
// what qemu's "max" CPU executes. A painted 4 KB stack (as on the RP2040), constructors, main, the
// stack's high-water mark, then the exit system call; output through the write system call. Not
// part of the RP2040 image.
#include <cstddef>
#include <cstdint>

extern "C" {
extern void (*__init_array_start[])() __attribute__((weak));
extern void (*__init_array_end[])() __attribute__((weak));
int main();

long botlab_syscall3(long number, long a, long b, long c) {
  register long r0 asm("r0") = a;
  register long r1 asm("r1") = b;
  register long r2 asm("r2") = c;
  register long r7 asm("r7") = number;
  asm volatile("svc #0" : "+r"(r0) : "r"(r1), "r"(r2), "r"(r7) : "memory");
  return r0;
}
void botlab_write(const char* s, std::size_t n) { botlab_syscall3(4, 1, reinterpret_cast<long>(s), static_cast<long>(n)); }
[[noreturn]] void _exit(int code) {
  for (;;) botlab_syscall3(1, code, 0, 0);
}
void* __dso_handle = nullptr;
int __cxa_atexit(void (*)(void*), void*, void*) { return 0; }

// The RP2040 image's main stack is 4 KB (rp2040.ld): here the program runs on a painted 4 KB
// stack of its own, and the untouched part gives the stack's high-water mark.
constexpr std::size_t kStackWords = 1024;
constexpr uint32_t kPaint = 0xdeadbeefu;
alignas(8) uint32_t botlab_stack[kStackWords];
int snprintf(char*, std::size_t, const char*, ...);

[[noreturn]] __attribute__((noinline, used)) void botlab_run_on_stack() {
  for (auto* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  const int rc = main();
  std::size_t untouched = 0;
  while (untouched < kStackWords && botlab_stack[untouched] == kPaint) ++untouched;
  char line[96];
  const int n = snprintf(line, sizeof line, "stack high-water mark: %u of %u bytes\n",
                         static_cast<unsigned>((kStackWords - untouched) * 4), static_cast<unsigned>(kStackWords * 4));
  botlab_write(line, static_cast<std::size_t>(n < 0 ? 0 : n));
  _exit(untouched == 0 ? 3 : rc);  // 3: the stack was used to its very end (it may have overflowed)
}

[[noreturn]] void _start() {
  for (auto& w : botlab_stack) w = kPaint;
  asm volatile("mov sp, %0\n\tbl botlab_run_on_stack" : : "r"(botlab_stack + kStackWords) : "memory");
  __builtin_unreachable();
}
}
