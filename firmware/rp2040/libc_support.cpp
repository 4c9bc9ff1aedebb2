// What the bare-metal image needs from a C/C++ runtime, heap-free (the pico-sdk likewise replaces
// newlib's printf with its own): a small snprintf for the firmware's status texts (newlib-nano's
// pulls in malloc), and libstdc++'s error paths as traps instead of exceptions.
#include <cstdarg>
#include <cstddef>
#include <cstdint>

namespace {

struct Out {
  char* buf;
  std::size_t cap, len = 0;
  void put(char c) {
    if (len + 1 < cap) buf[len] = c;
    ++len;
  }
  void puts(const char* s) {
    for (; s && *s; ++s) put(*s);
  }
};

void put_unsigned(Out& o, unsigned long long v, unsigned base = 10) {
  char tmp[24];
  int n = 0;
  do {
    const unsigned d = static_cast<unsigned>(v % base);
    tmp[n++] = static_cast<char>(d < 10 ? '0' + d : 'a' + d - 10);
    v /= base;
  } while (v != 0);
  while (n > 0) o.put(tmp[--n]);
}

void put_signed(Out& o, long long v) {
  if (v < 0) {
    o.put('-');
    put_unsigned(o, 0ULL - static_cast<unsigned long long>(v));
  } else {
    put_unsigned(o, static_cast<unsigned long long>(v));
  }
}

// %g-like: up to 6 significant digits, fixed notation, trailing zeros trimmed.
void put_double(Out& o, double v) {
  if (v != v) return o.puts("nan");
  if (v < 0) {
    o.put('-');
    v = -v;
  }
  if (v > 1e15) return o.puts("inf");
  int int_digits = 1;
  for (double p = 10.0; p <= v; p *= 10.0) ++int_digits;
  const int frac_digits = int_digits >= 6 ? 0 : 6 - int_digits;
  double scale = 1.0;
  for (int i = 0; i < frac_digits; ++i) scale *= 10.0;
  const auto scaled = static_cast<unsigned long long>(v * scale + 0.5);
  const auto scale_i = static_cast<unsigned long long>(scale);
  put_unsigned(o, scaled / scale_i);
  unsigned long long frac = scaled % scale_i;
  if (frac == 0) return;
  o.put('.');
  char digits[8];
  for (int i = frac_digits - 1; i >= 0; --i) {
    digits[i] = static_cast<char>('0' + frac % 10);
    frac /= 10;
  }
  int last = frac_digits - 1;
  while (last > 0 && digits[last] == '0') --last;
  for (int i = 0; i <= last; ++i) o.put(digits[i]);
}

}  // namespace

extern "C" int vsnprintf(char* buf, std::size_t cap, const char* fmt, va_list ap) {
  Out o{buf, cap};
  for (; *fmt; ++fmt) {
    if (*fmt != '%') {
      o.put(*fmt);
      continue;
    }
    ++fmt;
    while (*fmt == '-' || *fmt == '+' || *fmt == ' ' || *fmt == '0' || *fmt == '#' || *fmt == '.' ||
           (*fmt >= '1' && *fmt <= '9')) {
      ++fmt;  // flags, width and precision are accepted and ignored
    }
    int longs = 0;
    while (*fmt == 'l' || *fmt == 'h' || *fmt == 'z') longs += *fmt++ == 'l';
    switch (*fmt) {
      case 'd':
      case 'i':
        put_signed(o, longs >= 2 ? va_arg(ap, long long) : longs == 1 ? va_arg(ap, long) : va_arg(ap, int));
        break;
      case 'u':
        put_unsigned(o, longs >= 2 ? va_arg(ap, unsigned long long) : longs == 1 ? va_arg(ap, unsigned long) : va_arg(ap, unsigned));
        break;
      case 'x':
        put_unsigned(o, longs >= 2 ? va_arg(ap, unsigned long long) : longs == 1 ? va_arg(ap, unsigned long) : va_arg(ap, unsigned), 16);
        break;
      case 'f':
      case 'g':
      case 'e':
        put_double(o, va_arg(ap, double));
        break;
      case 's':
        o.puts(va_arg(ap, const char*));
        break;
      case 'c':
        o.put(static_cast<char>(va_arg(ap, int)));
        break;
      case '%':
        o.put('%');
        break;
      case '\0':
        --fmt;
        break;
      default:
        o.put('?');
        break;
    }
  }
  if (cap > 0) buf[o.len < cap ? o.len : cap - 1] = '\0';
  return static_cast<int>(o.len);
}

extern "C" int snprintf(char* buf, std::size_t cap, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  const int n = vsnprintf(buf, cap, fmt, ap);
  va_end(ap);
  return n;
}

// libstdc++'s error paths would throw (and allocate the exception): trap instead.
namespace std {
[[noreturn]] void __throw_length_error(const char*) { __builtin_trap(); }
[[noreturn]] void __throw_logic_error(const char*) { __builtin_trap(); }
[[noreturn]] void __throw_out_of_range_fmt(const char*, ...) { __builtin_trap(); }
[[noreturn]] void __throw_bad_alloc() { __builtin_trap(); }
[[noreturn]] void __throw_bad_array_new_length() { __builtin_trap(); }
[[noreturn]] void __throw_bad_optional_access() { __builtin_trap(); }
}  // namespace std

// A pure virtual call (a bug) traps; libsupc++'s version would pull in std::terminate's machinery.
extern "C" [[noreturn]] void __cxa_pure_virtual() { __builtin_trap(); }
