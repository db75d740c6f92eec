// SPDX-License-Identifier: MIT
// Instruction counting on qemu (mcu_bench.sh): the emulator's exec trace, one line per guest
// instruction (-singlestep -d exec,nochain), names the function of every instruction; what runs
// between a call to landloc_bench_begin and the next call to landloc_bench_end is counted.
#pragma once

#include "ports/cortex-m4/runtime/report.hpp"

extern "C" void landloc_bench_begin();
extern "C" void landloc_bench_end();

namespace landloc::mcu {

// A measured operation: reads its inputs from `context` and writes its results there.
using BenchOperation = void (*)(void* context);

// Writes "region <key>" to the console, then calls `operation(context)` between the markers.
// Out of line, so nothing but that call sits between them; mcu_bench.sh pairs the k-th name with
// the k-th count and subtracts the count of an empty operation (the call and its return).
void measure(Report& report, const char* key, BenchOperation operation, void* context);

}  // namespace landloc::mcu
