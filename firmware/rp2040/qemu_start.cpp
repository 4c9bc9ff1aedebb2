// Start-up for running the test image's code under qemu-arm (Linux user mode) to count the
// instructions of a control tick: the same Cortex-M0+ (ARMv6-M Thumb) code, which is a subset of
// what qemu's "max" CPU executes; constructors, main, then the exit system call. Output through
// the write system call. Not part of the RP2040 image.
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
[[noreturn]] void _start() {
  for (auto* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  _exit(main());
}
}
