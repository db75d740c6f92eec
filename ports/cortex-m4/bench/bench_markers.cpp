// SPDX-License-Identifier: MIT
// The markers stay out of line, in their own file and with different bodies, so that no
// inlining or identical-code folding can merge or remove them.
#include "ports/cortex-m4/bench/bench_markers.hpp"

extern "C" __attribute__((noinline, used)) void landloc_bench_begin() { asm volatile("nop"); }
extern "C" __attribute__((noinline, used)) void landloc_bench_end() { asm volatile("nop\n nop"); }

namespace landloc::mcu {

__attribute__((noinline)) void measure(Report& report, const char* key, BenchOperation operation, void* context) {
  report.s("region").s(key).end();
  landloc_bench_begin();
  operation(context);
  landloc_bench_end();
}

}  // namespace landloc::mcu
