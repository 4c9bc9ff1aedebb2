// Minimal Cortex-M0+ start-up for the RP2040 test image (no pico-sdk): vector table, .data copy,
// .bss clear, static constructors, main. Not bootable from flash as it is: the pico-sdk's boot2
// stage (which sets up execute-in-place) is missing; the image exists to be measured.
#include <cstdint>

extern "C" {
extern uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end, __stack_top;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main();
[[noreturn]] void reset_handler();
[[noreturn]] void default_handler() {
  for (;;) asm volatile("wfi");
}
void reset_handler() {
  for (uint32_t *src = &__data_load, *dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0;
  for (auto* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  (void)main();
  default_handler();
}
// Newlib's libc expects these from an OS; the image has none and must not need a heap.
void _exit(int) { default_handler(); }
// Static objects register their destructors here; firmware never exits, so nothing is kept.
void* __dso_handle = nullptr;
int __cxa_atexit(void (*)(void*), void*, void*) { return 0; }
}

__attribute__((section(".vectors"), used)) void* const g_vectors[16 + 32] = {
    &__stack_top, reinterpret_cast<void*>(&reset_handler),
    reinterpret_cast<void*>(&default_handler),  // NMI
    reinterpret_cast<void*>(&default_handler),  // HardFault
};
