# SPDX-License-Identifier: MIT
# Fails when core/ (LIB, a static library) or a linked image (IMAGE, an ELF) pulls in the heap or
# exceptions; prints flash/RAM per object file (LIB) or of the whole image (IMAGE).
#   cmake -DNM=arm-none-eabi-nm -DSIZE=arm-none-eabi-size [-DOBJDUMP=arm-none-eabi-objdump]
#         -DLIB=<lib.a>|-DIMAGE=<image.elf> -P check_symbols.cmake
# With OBJDUMP, a LIB with static constructors fails too.
set(forbidden malloc free calloc realloc _sbrk _Znwj _Znaj _ZdlPv _ZdaPv _ZdlPvj __cxa_throw __cxa_allocate_exception
    __cxa_begin_catch __gxx_personality_v0 _Unwind_Resume __cxa_guard_acquire __cxa_atexit __dynamic_cast)
if(LIB)
  # What the library needs from outside: nm -u lists "U <symbol>".
  execute_process(COMMAND ${NM} -u ${LIB} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
  set(target ${LIB})
  set(what "core/ must not use the heap, exceptions, RTTI or guarded statics on the MCU; it references")
else()
  # What the image contains or still lacks: any symbol type.
  execute_process(COMMAND ${NM} ${IMAGE} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
  set(target ${IMAGE})
  set(what "MCU image ${IMAGE} must not contain the heap or exceptions; it has")
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${target}")
endif()
set(found "")
foreach(sym IN LISTS forbidden)
  string(REGEX MATCH "[ \t][A-Za-z] ${sym}\n" hit "${symbols}")
  if(hit)
    list(APPEND found ${sym})
  endif()
endforeach()
if(found)
  message(FATAL_ERROR "${what}: ${found}")
endif()
if(LIB AND OBJDUMP)
  # The Crazyflie firmware never runs .init_array: core/ must not need static constructors.
  execute_process(COMMAND ${OBJDUMP} -h ${LIB} OUTPUT_VARIABLE sections)
  if(sections MATCHES "[ \t]\\.init_array")
    message(FATAL_ERROR "core/ has static constructors (.init_array), which the Crazyflie firmware never runs")
  endif()
endif()
if(LIB)
  execute_process(COMMAND ${SIZE} -t ${LIB} OUTPUT_VARIABLE sizes)
  message(STATUS "core/ for Cortex-M4 (text = flash, data+bss = RAM):\n${sizes}")
else()
  execute_process(COMMAND ${SIZE} ${IMAGE} OUTPUT_VARIABLE sizes)
  message(STATUS "${sizes}")
endif()
